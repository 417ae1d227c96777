"""Landmark geometry and the landmark detector against analytic answers on a synthetic flat hand (no MediaPipe):
the palm plane's normal and finger direction, the translation that reproduces the pixels, the open/closed rule,
depth from an aligned depth image, undistortion, and the depth error a wrong palm length causes."""
import cv2
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics
from jaco_hand_teleop.config_loading import load_config
from jaco_hand_teleop.detection import landmark_geometry as geometry
from jaco_hand_teleop.detection.landmark_debug_image import landmark_debug_image
from jaco_hand_teleop.detection.landmark_detector import DEPTH_FROM_IMAGE, DEPTH_FROM_SIZE, LandmarkDetector
from jaco_hand_teleop.detection.landmark_detector_config import LandmarkDetectorConfig
from jaco_hand_teleop.detection.landmark_geometry import HandLandmarks
from jaco_hand_teleop.errors import ConfigError
from synthetic_landmarks import PALM, hand_in_camera, palm_centre_of

CAMERA = CameraIntrinsics(width=640, height=480, fx=550.0, fy=560.0, cx=322.0, cy=236.0)
# palm facing the camera (normal -z), fingers up (-y): x = -y_cam, z = -z_cam, y = z x x = -x_cam
FACING_UP = np.column_stack([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])


def _random_rotations(n, seed=3):
    """Palm orientations within 60 degrees of facing the camera (the pose range of the teleoperation)."""
    rng = np.random.default_rng(seed)
    tilts = Rotation.from_rotvec(rng.uniform(-1.0, 1.0, (n, 3)) * np.radians(60.0) / np.sqrt(3.0))
    return [(t * Rotation.from_matrix(FACING_UP)).as_matrix() for t in tilts]


@pytest.mark.parametrize("right_hand", [True, False])
def test_palm_rotation_is_the_hand_frame(right_hand):
    for rotation in _random_rotations(20):
        shape = hand_in_camera(rotation, (0.05, -0.02, 0.7), is_open=True, right_hand=right_hand)
        np.testing.assert_allclose(geometry.palm_rotation(shape, right_hand), rotation, atol=1e-9)
        q = geometry.palm_quaternion(shape, right_hand)
        np.testing.assert_allclose(Rotation.from_quat(q).as_matrix(), rotation, atol=1e-9)


def test_a_right_hand_facing_the_camera_has_its_normal_towards_the_camera_and_x_up():
    shape = hand_in_camera(FACING_UP, (0.0, 0.0, 0.6), is_open=True)
    rotation = geometry.palm_rotation(shape, right_hand=True)
    np.testing.assert_allclose(rotation[:, 2], [0.0, 0.0, -1.0], atol=1e-12)
    np.testing.assert_allclose(rotation[:, 0], [0.0, -1.0, 0.0], atol=1e-12)
    # the same landmarks read as a left hand are a hand showing its back: the normal points away
    np.testing.assert_allclose(geometry.palm_rotation(shape, right_hand=False)[:, 2], [0.0, 0.0, 1.0], atol=1e-12)


def test_flat_palm_has_zero_plane_residual_and_a_bent_one_the_analytic_residual():
    shape = hand_in_camera(FACING_UP, (0.0, 0.0, 0.6), is_open=True)
    assert geometry.palm_plane_rms(shape) < 1e-12
    # offsets along the normal that no plane can absorb (orthogonal to 1, x and y over the five palm points)
    # leave the least-squares plane in place: the residual is their RMS
    palm = [geometry.WRIST, *geometry.FINGER_MCPS]
    basis = np.column_stack([np.ones(5), shape[palm, 0], shape[palm, 1]])
    offsets = np.random.default_rng(1).normal(0.0, 0.005, 5)
    offsets -= basis @ np.linalg.lstsq(basis, offsets, rcond=None)[0]
    bent = shape.copy()
    bent[palm, 2] += offsets
    assert geometry.palm_plane_rms(bent) == pytest.approx(np.sqrt(np.mean(offsets ** 2)), rel=1e-9)


def test_camera_translation_reproduces_the_pose_and_scales_with_the_palm_length():
    rng = np.random.default_rng(5)
    for rotation in _random_rotations(20):
        wrist = np.array([rng.uniform(-0.2, 0.2), rng.uniform(-0.15, 0.15), rng.uniform(0.4, 1.5)])
        camera_points = hand_in_camera(rotation, wrist, is_open=bool(rng.integers(2)))
        pixels = CAMERA.project(camera_points)
        shape = camera_points - camera_points.mean(axis=0)  # the model's shape: origin anywhere
        t = geometry.camera_translation(shape, pixels, CAMERA)
        np.testing.assert_allclose(shape + t, camera_points, atol=1e-9)
        # a palm length too large by 10 % puts every point 10 % farther along its ray: the documented error
        t_big = geometry.camera_translation(1.1 * shape, pixels, CAMERA)
        np.testing.assert_allclose(1.1 * shape + t_big, 1.1 * camera_points, atol=1e-9)


def test_open_hand_and_fist_by_finger_extension():
    cfg = LandmarkDetectorConfig()
    for rotation in _random_rotations(10):
        open_ext = geometry.finger_extension(hand_in_camera(rotation, (0, 0, 0.7), is_open=True))
        fist_ext = geometry.finger_extension(hand_in_camera(rotation, (0, 0, 0.7), is_open=False))
        assert np.all(open_ext > 1.3) and np.all(fist_ext < 1.0)
        is_open, confidence = geometry.openness(open_ext, cfg.extension_threshold, cfg.extension_scale)
        assert is_open and confidence > 0.95
        is_open, confidence = geometry.openness(fist_ext, cfg.extension_threshold, cfg.extension_scale)
        assert not is_open and confidence > 0.95
    # two fingers out, two curled (a "victory" sign) is not open, with low confidence
    mixed = np.array([1.35, 1.35, 0.7, 0.7])
    is_open, confidence = geometry.openness(mixed, cfg.extension_threshold, cfg.extension_scale)
    assert not is_open and confidence == pytest.approx(1.0 / 3.0, abs=0.01)


class _StandIn:
    """A landmark model that reports the given hands."""

    def __init__(self, hands):
        self.hands = hands

    def __call__(self, rgb):
        return self.hands


def _hand(camera_points, right_hand=True, score=0.95, camera=CAMERA):
    return HandLandmarks(pixels=camera.project(camera_points), shape=camera_points - camera_points[0],
                         right_hand=right_hand, score=score)


def _image(camera=CAMERA):
    return np.zeros((camera.height, camera.width, 3), np.uint8)


def test_detector_without_depth_finds_the_palm_centre_from_the_palm_length():
    rotation = _random_rotations(1, seed=9)[0]
    wrist = np.array([0.08, 0.05, 0.9])
    points = hand_in_camera(rotation, wrist, is_open=False)
    cfg = load_config(LandmarkDetectorConfig, {"palm_length": PALM})
    detection = LandmarkDetector(cfg, _StandIn([_hand(points)])).detect(_image(), CAMERA, 12.5)
    obs = detection.observation
    assert detection.status == "hand" and detection.depth_source == DEPTH_FROM_SIZE
    assert obs.present and not obs.is_open and obs.stamp == 12.5
    np.testing.assert_allclose(obs.position, palm_centre_of(rotation, wrist), atol=1e-9)
    np.testing.assert_allclose(Rotation.from_quat(obs.orientation).as_matrix(), rotation, atol=1e-9)
    u, v = CAMERA.project(palm_centre_of(rotation, wrist))  # the image centre of the landmarks is within a
    assert abs(obs.u - u) <= 1.5 and abs(obs.v - v) <= 1.5   # pixel of it (perspective), plus rounding
    assert obs.confidence == pytest.approx(0.95) and obs.orientation_confidence == pytest.approx(0.9)
    # a nominal palm length 10 % short of the user's puts the palm 10 % nearer along the same ray
    short = LandmarkDetector(load_config(LandmarkDetectorConfig, {"palm_length": 0.9 * PALM}),
                             _StandIn([_hand(points)])).detect(_image(), CAMERA, 0.0).observation
    np.testing.assert_allclose(short.position, 0.9 * palm_centre_of(rotation, wrist), atol=1e-9)


def test_detector_takes_depth_from_an_aligned_depth_image_of_another_resolution():
    wrist = np.array([-0.05, 0.1, 0.62])
    points = hand_in_camera(FACING_UP, wrist, is_open=True)
    cfg = LandmarkDetectorConfig()
    plane_mm = np.full((240, 320), 600, np.uint16)  # the palm is a plane at 0.600 m; depth at half resolution
    detection = LandmarkDetector(cfg, _StandIn([_hand(points)])).detect(_image(), CAMERA, 0.0, depth=plane_mm)
    assert detection.depth_source == DEPTH_FROM_IMAGE
    seen = CAMERA.back_project(*CAMERA.project(palm_centre_of(FACING_UP, wrist)), 0.6)
    expected = seen + cfg.depth_offset_open * seen / np.linalg.norm(seen)
    np.testing.assert_allclose(detection.observation.position, expected, atol=1e-6)
    # metres as float32 with holes: same answer; all holes: back to the palm size
    metres = np.where(np.arange(320)[None, :] % 2 == 0, 0.6, np.nan).astype(np.float32) * np.ones((240, 1))
    again = LandmarkDetector(cfg, _StandIn([_hand(points)])).detect(_image(), CAMERA, 0.0, depth=metres)
    np.testing.assert_allclose(again.observation.position, expected, atol=1e-6)
    holes = LandmarkDetector(cfg, _StandIn([_hand(points)])).detect(_image(), CAMERA, 0.0,
                                                                  depth=np.zeros((240, 320), np.uint16))
    assert holes.depth_source == DEPTH_FROM_SIZE and holes.observation.present


def test_detector_undistorts_the_landmarks_of_a_distorted_image():
    rotation = _random_rotations(1, seed=4)[0]
    wrist = np.array([0.25, -0.15, 0.8])  # near the corner, where distortion moves pixels most
    points = hand_in_camera(rotation, wrist, is_open=True)
    distortion = np.array([-0.3, 0.1, 0.001, -0.002, 0.0])
    distorted, _ = cv2.projectPoints(points, np.zeros(3), np.zeros(3), CAMERA.k_matrix, distortion)
    hand = HandLandmarks(pixels=distorted.reshape(-1, 2), shape=points - points[0], right_hand=True, score=0.9)
    cfg = load_config(LandmarkDetectorConfig, {"palm_length": PALM})
    detector = LandmarkDetector(cfg, _StandIn([hand]))
    corrected = detector.detect(_image(), CAMERA, 0.0, distortion=distortion).observation
    np.testing.assert_allclose(corrected.position, palm_centre_of(rotation, wrist), atol=1e-4)
    ignored = detector.detect(_image(), CAMERA, 0.0).observation
    assert np.linalg.norm(ignored.position - palm_centre_of(rotation, wrist)) > 5e-3


def test_detector_reports_the_largest_hand_and_rejects_bad_images():
    near = hand_in_camera(FACING_UP, (0.1, 0.0, 0.5), is_open=True)
    far = hand_in_camera(FACING_UP, (-0.1, 0.0, 1.5), is_open=False)
    detector = LandmarkDetector(load_config(LandmarkDetectorConfig, {"palm_length": PALM}),
                                _StandIn([_hand(far), _hand(near)]))
    obs = detector.detect(_image(), CAMERA, 0.0).observation
    np.testing.assert_allclose(obs.position, palm_centre_of(FACING_UP, (0.1, 0.0, 0.5)), atol=1e-9)
    assert detector.detect(np.zeros((480, 640), np.uint8), CAMERA, 0.0).status == "invalid image"
    assert detector.detect(np.zeros((240, 320, 3), np.uint8), CAMERA, 0.0).status == "invalid image"
    empty = LandmarkDetector(LandmarkDetectorConfig(), _StandIn([])).detect(_image(), CAMERA, 3.0)
    assert empty.status == "no hand" and not empty.observation.present and empty.observation.stamp == 3.0


def test_config_rejects_a_bad_range_naming_the_key():
    with pytest.raises(ConfigError, match="palm_length"):
        load_config(LandmarkDetectorConfig, {"palm_length": 0.5}, section="landmark_detector")
    with pytest.raises(ConfigError, match="min_range"):
        load_config(LandmarkDetectorConfig, {"min_range": 3.0, "max_range": 1.0}, section="landmark_detector")


def test_a_wrong_focal_length_scales_the_distance_and_leaves_the_sideways_position():
    # the documented error of a wrong default field of view: z scales with the focal length, x and y stay
    points = hand_in_camera(FACING_UP, (0.1, -0.05, 0.7), is_open=True)
    pixels = CAMERA.project(points)
    shape = points - points[0]
    wide = CameraIntrinsics(width=640, height=480, fx=1.2 * CAMERA.fx, fy=1.2 * CAMERA.fy, cx=CAMERA.cx, cy=CAMERA.cy)
    true_centre = geometry.palm_centre(points)
    centre = geometry.palm_centre(shape) + geometry.camera_translation(shape, pixels, wide)
    assert centre[2] / true_centre[2] == pytest.approx(1.2, rel=0.01)
    np.testing.assert_allclose(centre[:2], true_centre[:2], atol=0.002)


def test_debug_image_draws_the_reported_hand_on_a_copy():
    points = hand_in_camera(FACING_UP, (0.0, 0.0, 0.6), is_open=True)
    hand = _hand(points)
    rgb = _image()
    detection = LandmarkDetector(LandmarkDetectorConfig(), _StandIn([hand])).detect(rgb, CAMERA, 0.0)
    drawn = landmark_debug_image(rgb, detection)
    assert drawn.shape == rgb.shape and not rgb.any()  # the input is left as it was
    tip = np.rint(hand.pixels[12]).astype(int)  # the middle finger's tip is marked
    assert drawn[tip[1], tip[0]].any()
    empty = landmark_debug_image(rgb, LandmarkDetector(LandmarkDetectorConfig(), _StandIn([])).detect(rgb, CAMERA, 0.0))
    assert not empty[100:].any()  # only the status line
