"""Renderer geometry against analytic depths (noise off) and the open/closed contract."""
import numpy as np
import pytest

from jaco_hand_teleop.camera.hand_model import PALM_HALF_THICKNESS
from jaco_hand_teleop.camera.hand_scene import HandPose, Scene, body_primitives, random_scene
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH
from jaco_hand_teleop.camera.kinect_noise import apply_kinect_noise
from jaco_hand_teleop.camera.primitives import HAND_PARTS, Part
from jaco_hand_teleop.camera import renderer
from jaco_hand_teleop.camera.ray_casting import RayGrid, draw
from jaco_hand_teleop.camera.renderer import render_scene
from jaco_hand_teleop.camera.routine import routine_scene
from jaco_hand_teleop.control.scripted_hand_routine import ScriptedHandConfig

K = KINECT_V1_DEPTH
EMPTY = dict(torso=False, head=False, furniture=False, forearm=False)


def test_empty_room_matches_plane_intersections():
    frame = render_scene(Scene(hand=None, **EMPTY), noise=False)
    v, u = np.mgrid[0:K.height, 0:K.width]
    x, y = (u - K.cx) / K.fx, (v - K.cy) / K.fy
    with np.errstate(divide="ignore"):
        floor = np.where(y > 0, 1.0 / y, np.inf)            # floor 1.0 m below the camera
        side = np.where(x != 0, 1.9 / np.abs(x), np.inf)    # side walls at |x| = 1.9 m
    expected = np.minimum(np.minimum(floor, side), 3.2)
    np.testing.assert_allclose(frame.depth_m, expected, rtol=1e-5)
    assert frame.depth_mm[0, K.width // 2] == 3200
    assert not frame.truth.present


def test_palm_surface_depth_at_centre_pixel():
    frame = render_scene(Scene(hand=HandPose(position=(0.0, 0.0, 0.7)), **EMPTY), noise=False)
    assert frame.truth.present and (frame.truth.u, frame.truth.v) == (320, 240)
    assert frame.depth_m[240, 320] == pytest.approx(0.7 - PALM_HALF_THICKNESS, abs=2e-4)
    assert frame.labels[240, 320] == Part.PALM


def test_sphere_like_palm_edge_follows_ellipsoid_width():
    # the palm ellipsoid's half-width across the fingers' direction (palm y = camera -x) is 43 mm at 0.7 m
    frame = render_scene(Scene(hand=HandPose(position=(0.0, 0.0, 0.7)), **EMPTY), noise=False)
    row = frame.labels[K.height // 2 + 20]   # below the centre: palm only, no thumb
    cols = np.nonzero(np.isin(row, HAND_PARTS))[0]
    width_m = (cols.max() - cols.min() + 1) * 0.684 / K.fx
    assert 0.07 < width_m < 0.095


def _hand_pixels(openness):
    frame = render_scene(Scene(hand=HandPose(openness=openness), **EMPTY), noise=False)
    return frame, np.isin(frame.labels, HAND_PARTS)


def test_fist_is_compact_and_open_hand_has_long_fingers():
    open_frame, open_mask = _hand_pixels(1.0)
    fist_frame, fist_mask = _hand_pixels(0.0)
    assert open_mask.sum() > 1.5 * fist_mask.sum()
    # open: the middle fingertip is ~14 cm above the palm centre (fingers up, image row decreases)
    top_open = np.nonzero(open_mask.any(1))[0].min()
    top_fist = np.nonzero(fist_mask.any(1))[0].min()
    assert (240 - top_open) * 0.7 / K.fx > 0.13
    assert (240 - top_fist) * 0.7 / K.fx < 0.09
    # the fist's curled fingers stand out in front of the palm surface
    assert fist_frame.depth_m[fist_mask].min() < 0.7 - PALM_HALF_THICKNESS - 0.02
    assert open_frame.depth_m[open_mask].min() > 0.7 - PALM_HALF_THICKNESS - 0.012


def test_random_scenes_render_with_valid_types():
    rng = np.random.default_rng(3)
    for _ in range(5):
        frame = render_scene(random_scene(rng), rng=rng)
        assert frame.depth_mm.dtype == np.uint16 and frame.depth_mm.shape == (K.height, K.width)
        assert frame.rgb.dtype == np.uint8 and frame.rgb.shape == (K.height, K.width, 3)
        assert frame.truth.is_finite()


def _scenes_for_layer_check():
    routine = ScriptedHandConfig(start=(0.0, 0.0, 0.7))
    moving = [routine_scene(t, routine)[1] for t in (2.6, 2.7, 4.0, 11.0)]   # the person layer is reused
    return moving + [random_scene(np.random.default_rng(seed), p_absent=0.0) for seed in range(3)]


def test_cached_layers_give_the_whole_frame_render():
    # the renderer casts in layers and recomputes shadow, edge holes and shading only where a layer changed the
    # image: everything cast over the room at once and the sensor model run on the whole frame with the same
    # random draws must give the same images
    grid = RayGrid(K)
    for seed, scene in enumerate(_scenes_for_layer_check()):
        frame = render_scene(scene, rng=np.random.default_rng(seed))
        room = renderer._room(K, scene.room, scene.wall_distance, scene.floor_height, scene.side_wall_x,
                              scene.furniture_boxes if scene.furniture else ())
        inv, labels = room.inverse_depth.copy(), room.labels.copy()
        for prim in body_primitives(scene):
            draw(grid, prim, inv, labels)
        np.testing.assert_array_equal(frame.inverse_depth, inv)
        np.testing.assert_array_equal(frame.labels, labels)
        np.testing.assert_array_equal(frame.depth_mm, apply_kinect_noise(inv, K.fx, np.random.default_rng(seed)))
        np.testing.assert_array_equal(frame.rgb, renderer._shade(inv, labels, K.fx))
