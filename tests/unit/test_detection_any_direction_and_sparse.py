"""The depth detector with the arm entering from any side of the image, on sparse active-stereo depth and at
other resolutions: palm errors against the renderer's ground truth, in metres."""
import numpy as np
import pytest

from jaco_hand_teleop.camera.hand_scene import HandPose, Scene
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH, CameraIntrinsics
from jaco_hand_teleop.camera.kinect_noise import KinectNoise
from jaco_hand_teleop.camera.rolled_view import render_rolled, upright_intrinsics
from jaco_hand_teleop.camera.stereo_noise import SPARSE_SR305, ActiveStereoNoise
from jaco_hand_teleop.detection.arm_direction import DOWN, arm_direction
from jaco_hand_teleop.detection.depth_image import fill_sparse_holes
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.hand_detector import HandDetector


def test_the_arm_direction_points_to_where_the_silhouette_leaves_the_image():
    mask = np.zeros((30, 20), bool)
    mask[0:20, 8:12] = True          # an arm from the top border down to a hand
    mask[18:26, 5:15] = True
    hand = (22, 10)
    assert np.allclose(arm_direction(mask, (True, False, False, False), hand), (-1.0, 0.0), atol=0.05)
    assert np.allclose(arm_direction(mask.T, (False, True, False, False), hand[::-1]), (0.0, -1.0), atol=0.05)
    assert arm_direction(mask, (False, False, False, False), hand) == DOWN        # nothing on the border
    assert arm_direction(mask, (True, False, False, False), (1, 10)) == DOWN      # the hand is what the border cuts
    assert arm_direction(np.ones((10, 10), bool), (True, True, True, True), (5, 5)) == DOWN   # border all round


def _hand_with_forearm(turns, cam, sensor, openness, seed, z=0.55):
    """An upright hand whose forearm runs straight down out of the (upright) image, seen rolled."""
    upright = upright_intrinsics(cam, turns)
    position = tuple(upright.back_project(upright.width / 2, upright.height * 0.55, z))
    scene = Scene(hand=HandPose(position, openness=openness), forearm_direction=(0.0, 1.0, 0.15), torso=False,
                  head=False)
    return render_rolled(scene, cam, turns, np.random.default_rng(seed), sensor)


@pytest.mark.parametrize("turns", [1, 2, 3])
@pytest.mark.parametrize("openness", [1.0, 0.0])
def test_an_arm_entering_from_the_side_or_top_leaves_the_palm_on_the_hand(turns, openness):
    cam = KINECT_V1_DEPTH
    frame = _hand_with_forearm(turns, cam, KinectNoise(), openness, seed=turns)
    below = HandDetector(cam, DetectorConfig(arm_prior="below")).detect(frame.depth_mm, 0.0).observation
    ours = HandDetector(cam, DetectorConfig()).detect(frame.depth_mm, 0.0).observation
    assert ours.present and np.linalg.norm(ours.position - frame.truth.position) < 0.025
    assert ours.is_open == frame.truth.is_open
    if turns == 2:   # the old prior puts the palm on the forearm at the top border
        assert not below.present or np.linalg.norm(below.position - frame.truth.position) > 0.05


def test_sparse_depth_keeps_the_hand_found():
    frame = _hand_with_forearm(0, KINECT_V1_DEPTH, SPARSE_SR305, 1.0, seed=4)
    hand = frame.labels == 1
    assert np.mean(frame.depth_mm[hand] > 0) < 0.3
    filled = fill_sparse_holes(frame.depth_mm, 4, 0.6)
    assert np.mean(filled[hand] > 0) > 0.85
    obs = HandDetector(KINECT_V1_DEPTH, DetectorConfig()).detect(frame.depth_mm, 0.0).observation
    assert obs.present and np.linalg.norm(obs.position - frame.truth.position) < 0.03


def test_a_dense_kinect_frame_is_not_filled():
    frame = _hand_with_forearm(0, KINECT_V1_DEPTH, KinectNoise(), 1.0, seed=5)
    assert fill_sparse_holes(frame.depth_mm, 4, 0.6) is frame.depth_mm


@pytest.mark.parametrize("cam, sensor", [
    (CameraIntrinsics(width=320, height=240, fx=290.0, fy=290.0, cx=159.5, cy=119.5), KinectNoise()),
    (CameraIntrinsics(width=848, height=480, fx=426.0, fy=426.0, cx=423.5, cy=239.5), ActiveStereoNoise()),
    (CameraIntrinsics(width=1280, height=720, fx=640.0, fy=640.0, cx=639.5, cy=359.5), ActiveStereoNoise())])
def test_other_resolutions_give_the_same_metric_accuracy(cam, sensor):
    errors = []
    for seed in range(3):
        frame = _hand_with_forearm(0, cam, sensor, 1.0, seed=seed, z=0.7)
        obs = HandDetector(cam, DetectorConfig()).detect(frame.depth_mm, 0.0).observation
        errors.append(np.linalg.norm(obs.position - frame.truth.position) if obs.present else np.inf)
    assert np.median(errors) < 0.02
