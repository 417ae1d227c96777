"""Renderer geometry against analytic depths and ray marching (noise off), the shape of the forearm and the fist,
and the open/closed contract."""
import cv2
import numpy as np
import pytest

from jaco_hand_teleop.camera.hand_model import PALM_HALF_THICKNESS
from jaco_hand_teleop.camera.hand_scene import HandPose, Scene, body_primitives, random_scene
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH
from jaco_hand_teleop.camera.kinect_noise import apply_kinect_noise
from jaco_hand_teleop.camera.primitives import HAND_PARTS, EllipticFrustum, Part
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


def _inside_frustum_or_caps(points, fr):
    """Reference point-in-solid test of an EllipticFrustum (float64): the side's cross-section or an end cap."""
    rot = fr.frame()
    length = np.linalg.norm(np.subtract(fr.p1, fr.p0))
    q = (points - fr.p0) @ rot                                  # width, thickness, along the axis [m]
    grow = 1.0 + (fr.taper - 1.0) * q[..., 2] / length
    a, b = fr.semi_axes
    side = ((q[..., 0] / (a * grow)) ** 2 + (q[..., 1] / (b * grow)) ** 2 <= 1) & (q[..., 2] >= 0) & \
        (q[..., 2] <= length)
    caps = np.zeros_like(side)
    for cap in fr.end_caps():
        c = (points - cap.centre) @ cap.rotation / cap.semi_axes
        caps |= (c ** 2).sum(-1) <= 1
    return side | caps


def test_elliptic_frustum_depth_matches_ray_marching():
    # a forearm-like frustum seen obliquely: every pixel's depth equals the first point along its ray that lies in
    # the solid (0.1 mm marching steps, float64), and pixels whose ray misses it stay empty
    p0, p1 = np.array([0.03, -0.05, 0.70]), np.array([-0.05, 0.15, 0.85])
    axis = (p1 - p0) / np.linalg.norm(p1 - p0)
    width = np.cross(axis, [0.3, 0.0, 1.0])
    fr = EllipticFrustum(p0, p1, width / np.linalg.norm(width), (0.029, 0.016), 1.3, Part.FOREARM)
    grid = RayGrid(K)
    inv = np.zeros(grid.x.shape, np.float32)
    labels = np.zeros(grid.x.shape, np.uint8)
    draw(grid, fr, inv, labels)
    rng = np.random.default_rng(0)
    hit = np.argwhere(inv > 0)
    pixels = np.vstack([hit[rng.choice(len(hit), 150, replace=False)],
                        np.argwhere(inv == 0)[rng.choice(int((inv == 0).sum()), 150, replace=False)]])
    t = np.arange(0.55, 1.0, 1e-4)
    for v, u in pixels:
        ray = np.array([(u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0])
        inside = _inside_frustum_or_caps(t[:, None] * ray, fr)
        if not inside.any():
            assert inv[v, u] == 0, (v, u)
            continue
        assert 1.0 / inv[v, u] == pytest.approx(t[np.argmax(inside)], abs=2e-4), (v, u)
        assert labels[v, u] == Part.FOREARM


def _straight_forearm_frame():
    # palm facing the camera, fingers up, forearm straight down (continuing the palm's x axis)
    scene = Scene(hand=HandPose(position=(0.0, 0.0, 0.7)), forearm_direction=(0.0, 1.0, 0.0),
                  **dict(EMPTY, forearm=True, room=False))
    return render_scene(scene, noise=False)


def test_forearm_is_flat_at_the_wrist_and_widens_towards_the_elbow():
    frame = _straight_forearm_frame()
    forearm = frame.labels == Part.FOREARM
    wrist_row = 239.5 + K.fy * 0.052 / 0.7              # the wrist is 52 mm below the palm centre
    rows = np.arange(forearm.shape[0])
    near_wrist = forearm & ((rows > wrist_row) & (rows < wrist_row + K.fy * 0.10 / 0.7))[:, None]
    # no nearer than the palm's surface plane within 10 cm of the wrist (within the palm's depth quantum)
    assert frame.depth_m[near_wrist].min() >= 0.7 - PALM_HALF_THICKNESS - 1e-3
    widths = [forearm[int(wrist_row + K.fy * s / 0.7)].sum() * 0.7 / K.fx for s in (0.03, 0.22)]
    assert 0.055 <= widths[0] <= 0.062 and 0.070 <= widths[1] <= 0.080   # [m] ~58 mm at the wrist, ~73 near the elbow


def test_palm_to_forearm_join_has_no_ledge():
    # along the middle column from the palm centre down the wrist onto the forearm, neighbouring pixels differ by
    # less than 5 mm in depth (a straight wrist and the default "stop" pose, wrist extended 53 deg)
    for direction in ((0.0, 1.0, 0.0), (0.0, 0.6, 0.8)):
        scene = Scene(hand=HandPose(position=(0.0, 0.0, 0.7)), forearm_direction=direction,
                      **dict(EMPTY, forearm=True, room=False))
        frame = render_scene(scene, noise=False)
        column = frame.depth_m[240:int(239.5 + K.fy * 0.15 / 0.7), 318:323].astype(np.float64)
        assert np.isfinite(column).all()
        assert np.abs(np.diff(column, axis=0)).max() < 0.005


def _depth_steps(frame, parts):
    """Depth differences [m] between 4-neighbours inside the hand's silhouette (its 2 px outline left out) where
    both pixels show one of ``parts``."""
    hand = np.isin(frame.labels, HAND_PARTS)
    inner = cv2.erode(hand.astype(np.uint8), np.ones((5, 5), np.uint8)).astype(bool) & \
        np.isin(frame.labels, parts)
    depth = frame.depth_m.astype(np.float64)
    return np.concatenate([np.abs(depth[1:] - depth[:-1])[inner[1:] & inner[:-1]],
                           np.abs(depth[:, 1:] - depth[:, :-1])[inner[:, 1:] & inner[:, :-1]]])


@pytest.mark.parametrize("distance, openness", [(0.5, 0.0), (0.7, 0.0), (0.7, 0.15), (0.9, 0.1)])
def test_frontal_fist_front_has_no_depth_steps(distance, openness):
    # the curled fingers touch side by side and the thumb lies across them: no step over 1 cm between
    # neighbouring pixels of the fist's front (fingers and thumb)
    frame = render_scene(Scene(hand=HandPose(position=(0.0, 0.0, distance), openness=openness), **EMPTY),
                         noise=False)
    steps = _depth_steps(frame, (Part.FINGER, Part.THUMB))
    assert len(steps) > 1000 and steps.max() < 0.010


def test_open_hand_fingers_stay_spread():
    # half-way up the fingers of an open hand the four fingers are separate runs with background between them
    frame = render_scene(Scene(hand=HandPose(position=(0.0, 0.0, 0.7), openness=1.0), **EMPTY), noise=False)
    row = frame.labels[int(239.5 - K.fy * 0.10 / 0.7)] == Part.FINGER   # 10 cm above the palm centre
    assert np.count_nonzero(np.diff(row.astype(np.int8)) == 1) == 4
