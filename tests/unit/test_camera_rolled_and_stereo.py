"""The rolled camera (arm entering from any side) and the active-stereo sensor models, against analytic
references: the palm's ground-truth pixel shows the palm, a rolled view is the upright image turned, depth noise
grows as z^2 * subpixel / (fx * baseline), the occlusion band has the stereo geometry's width, the sparse model
reads the share of pixels it is made for."""
import numpy as np
import pytest

from jaco_hand_teleop.camera.hand_scene import HandPose, Scene
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH, CameraIntrinsics
from jaco_hand_teleop.camera.kinect_noise import KinectNoise
from jaco_hand_teleop.camera.primitives import Part
from jaco_hand_teleop.camera.renderer import render_scene
from jaco_hand_teleop.camera.rolled_view import render_rolled, roll_rotation, upright_intrinsics
from jaco_hand_teleop.camera.stereo_noise import SPARSE_SR305, ActiveStereoNoise, apply_stereo_noise

OFF_CENTRE = CameraIntrinsics(width=320, height=200, fx=300.0, fy=310.0, cx=150.0, cy=90.0)


@pytest.mark.parametrize("turns", [0, 1, 2, 3])
@pytest.mark.parametrize("cam", [KINECT_V1_DEPTH, OFF_CENTRE])
def test_the_rolled_truth_pixel_shows_the_palm_and_the_image_is_the_upright_one_turned(turns, cam):
    scene = Scene(hand=HandPose((0.04, 0.03, 0.7)))
    frame = render_rolled(scene, cam, turns, np.random.default_rng(0), KinectNoise())
    assert frame.depth_mm.shape == (cam.height, cam.width)
    truth = frame.truth
    assert truth.present and frame.labels[truth.v, truth.u] == Part.PALM
    # the palm centre's pixel computed from the upright camera's own projection, then turned
    upright = upright_intrinsics(cam, turns)
    u0, v0 = upright.project(np.array(scene.hand.position))
    marker = np.zeros((upright.height, upright.width), np.uint8)
    marker[int(round(v0)), int(round(u0))] = 1
    v, u = np.argwhere(np.rot90(marker, turns))[0]
    assert abs(u - truth.u) <= 1 and abs(v - truth.v) <= 1
    assert np.allclose(truth.position, roll_rotation(turns) @ np.array(scene.hand.position))
    plain = render_scene(scene, upright, noise=False, with_rgb=False)
    assert np.array_equal(frame.inverse_depth, np.rot90(plain.inverse_depth, turns))


def test_stereo_depth_noise_grows_with_depth_squared():
    model = ActiveStereoNoise(valid_fraction=1.0, edge_jump=1e9)
    for z in (0.6, 1.2, 2.4):
        depth = apply_stereo_noise(np.full((240, 320), 1.0 / z, np.float32), 430.0, np.random.default_rng(1), model)
        expected = z * z * model.subpixel / (430.0 * model.baseline) * 1000.0   # [mm]
        assert abs(np.mean(depth) - 1000.0 * z) < 0.3 * expected + 0.5
        assert 0.7 * expected - 0.5 < np.std(depth.astype(float)) < 1.3 * expected + 0.5


def test_stereo_occlusion_band_left_of_a_near_box():
    # a box at 1 m over columns 300..399 before a wall at 3 m: the second imager, 5 cm to the right, cannot see
    # 430 * 0.05 * (1/1 - 1/3) = 14.3 px of the wall left of the box
    inv = np.full((20, 640), 1.0 / 3.0, np.float32)
    inv[:, 300:400] = 1.0
    model = ActiveStereoNoise(valid_fraction=1.0, subpixel=0.0, edge_jump=1e9)
    depth = apply_stereo_noise(inv, 430.0, np.random.default_rng(0), model)
    missing = np.nonzero(depth[10] == 0)[0]
    assert missing.min() >= 284 and missing.max() < 300 and abs(missing.size - 14.3) <= 1.5


def test_the_sparse_model_reads_a_fifth_of_the_pixels_in_range_and_none_beyond():
    inv = np.full((240, 320), 1.0 / 0.8, np.float32)
    inv[:, :100] = 1.0 / 2.5     # beyond the SR305's 1.5 m
    depth = apply_stereo_noise(inv, 300.0, np.random.default_rng(2), SPARSE_SR305)
    assert not depth[:, :100].any()
    assert 0.15 < np.mean(depth[:, 130:] > 0) < 0.25
