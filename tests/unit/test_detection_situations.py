"""Hand detector on rendered frames with ground truth, one situation each (the renderer is the synthetic camera)."""
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.camera.hand_scene import HandPose, Scene
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH
from jaco_hand_teleop.camera.renderer import render_scene
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.hand_detector import HandDetector

CAM = KINECT_V1_DEPTH
FACING = Rotation.from_quat(HandPose().orientation)


def _detect(scene, seed=0, detector=None, stamp=0.0):
    frame = render_scene(scene, CAM, np.random.default_rng(seed), with_rgb=False)
    detector = detector or HandDetector(CAM, DetectorConfig())
    return frame.truth, detector.detect(frame.depth_mm, stamp)


def _angle_deg(a, b):
    return float(np.degrees(np.arccos(np.clip(np.dot(a, b) / np.linalg.norm(a) / np.linalg.norm(b), -1, 1))))


def _tilted(pitch_deg, yaw_deg, roll_deg):
    return tuple((Rotation.from_euler("xyz", [pitch_deg, yaw_deg, roll_deg], degrees=True) * FACING).as_quat())


@pytest.mark.parametrize("z", [0.55, 0.8, 1.15])
def test_open_palm_facing_the_camera_gives_centre_normal_and_finger_direction(z):
    truth, det = _detect(Scene(hand=HandPose((0.02, -0.03, z), openness=1.0)))
    obs = det.observation
    assert obs.present and obs.is_open
    assert np.linalg.norm(obs.position - truth.position) < 0.015
    assert abs(obs.u - truth.u) <= 12 and abs(obs.v - truth.v) <= 12
    r_true, r_est = Rotation.from_quat(truth.orientation).as_matrix(), Rotation.from_quat(obs.orientation).as_matrix()
    assert _angle_deg(r_est[:, 2], r_true[:, 2]) < 15.0  # palm normal
    assert _angle_deg(r_est[:, 0], r_true[:, 0]) < 20.0  # towards the middle finger
    assert obs.orientation_confidence > 0.5


def test_tilted_palm_normal_follows_the_tilt():
    truth, det = _detect(Scene(hand=HandPose((0.0, 0.0, 0.75), _tilted(0.0, 30.0, 0.0), 1.0)))
    normal_est = Rotation.from_quat(det.observation.orientation).as_matrix()[:, 2]
    normal_true = Rotation.from_quat(truth.orientation).as_matrix()[:, 2]
    assert _angle_deg(normal_true, [0, 0, -1]) > 25.0  # the reference really is tilted
    assert _angle_deg(normal_est, normal_true) < 12.0


@pytest.mark.parametrize("z", [0.6, 0.9, 1.15])
def test_fist_is_closed_and_located(z):
    truth, det = _detect(Scene(hand=HandPose((0.0, 0.0, z), openness=0.0)))
    obs = det.observation
    assert obs.present and not obs.is_open
    assert np.linalg.norm(obs.position - truth.position) < 0.03


def test_fist_with_a_straight_wrist_gets_the_palm_frame_with_less_confidence_than_an_open_hand():
    fist_truth, fist = _detect(Scene(hand=HandPose((0.0, 0.0, 0.8), openness=0.0), forearm_direction=(0, 1, 0)))
    _, open_hand = _detect(Scene(hand=HandPose((0.0, 0.0, 0.8), openness=1.0), forearm_direction=(0, 1, 0)))
    r_true = Rotation.from_quat(fist_truth.orientation).as_matrix()
    r_est = Rotation.from_quat(fist.observation.orientation).as_matrix()
    assert not fist.observation.is_open
    assert _angle_deg(r_est[:, 2], r_true[:, 2]) < 15.0  # palm normal (the fist's front is not the palm plane)
    assert _angle_deg(r_est[:, 0], r_true[:, 0]) < 15.0  # towards the middle finger's knuckle
    assert 0.0 < fist.observation.orientation_confidence < open_hand.observation.orientation_confidence


def test_torso_just_behind_the_hand_does_not_capture_the_palm():
    # the hand held 7 cm in front of the chest, the forearm hanging down in front of the torso (the default
    # forearm, down and back, would end inside the body)
    truth, det = _detect(Scene(hand=HandPose((0.0, 0.0, 0.9), openness=1.0), torso_depth_offset=0.07,
                               torso_lateral_offset=(0.05, 0.15), forearm_direction=(0.3, 0.95, 0.05)))
    assert det.observation.present
    assert np.linalg.norm(det.observation.position - truth.position) < 0.025


def test_forearm_towards_the_camera_does_not_capture_the_palm():
    truth, det = _detect(Scene(hand=HandPose((0.0, -0.05, 0.9), openness=1.0),
                               forearm_direction=(0.1, 0.7, -0.7)))
    assert det.observation.present
    assert np.linalg.norm(det.observation.position - truth.position) < 0.03


@pytest.mark.parametrize("scene", [Scene(hand=None), Scene(hand=None, torso=False, head=False),
                                   Scene(hand=None, body_position=(0.0, 0.2, 0.9))])
def test_no_false_hand_on_the_room_or_the_body_alone(scene):
    truth, det = _detect(scene)
    assert not truth.present
    assert not det.observation.present


def test_hand_nearer_than_the_sensor_minimum_is_not_reported():
    truth, det = _detect(Scene(hand=HandPose((0.0, 0.0, 0.3), openness=1.0)))
    assert not truth.present and not det.observation.present


def test_hand_beyond_the_working_distance_is_background():
    scene = Scene(hand=HandPose((0.0, 0.0, 1.5), openness=1.0), torso_depth_offset=0.3)
    truth, near_limit = _detect(scene, detector=HandDetector(CAM, DetectorConfig(max_hand_distance=1.3)))
    _, far_limit = _detect(scene, detector=HandDetector(CAM, DetectorConfig(max_hand_distance=2.0)))
    assert truth.present and not near_limit.observation.present
    assert far_limit.observation.present
    assert np.linalg.norm(far_limit.observation.position - truth.position) < 0.03


def test_hand_partly_out_of_frame_is_still_found():
    position = tuple(CAM.back_project(15.0, 240.0, 0.8))
    truth, det = _detect(Scene(hand=HandPose(position, openness=1.0)))
    assert truth.present and det.observation.present
    assert np.linalg.norm(det.observation.position - truth.position) < 0.04


@pytest.mark.parametrize("openness, v", [(1.0, 5.0), (0.0, 10.0)])
def test_hand_with_the_fingers_out_of_the_top_of_the_frame_keeps_open_or_closed(openness, v):
    # palm centre v px below the top border at 0.8 m: an open hand's fingers (up to ~0.14 m = 100 px above it)
    # are out of view, so the reach alone would read it as a fist
    position = tuple(CAM.back_project(320.0, v, 0.8))
    truth, det = _detect(Scene(hand=HandPose(position, openness=openness)))
    assert truth.present and det.observation.present
    assert det.openness.reach < DetectorConfig().open_reach  # the reach cannot tell: the palm's flatness does
    assert det.observation.is_open == truth.is_open


def test_tracking_follows_a_moving_hand_and_recovers_after_a_jump():
    detector = HandDetector(CAM, DetectorConfig())
    path = [(0.00, 0.0, 0.8), (0.02, 0.0, 0.8), (0.04, 0.01, 0.81), (0.06, 0.01, 0.82)]
    tracked = []
    for i, p in enumerate(path):
        truth, det = _detect(Scene(hand=HandPose(p)), seed=i, detector=detector, stamp=i / 30.0)
        assert np.linalg.norm(det.observation.position - truth.position) < 0.015
        tracked.append(det.tracked)
    assert tracked == [False, True, True, True]
    truth, det = _detect(Scene(hand=HandPose((-0.3, 0.1, 1.0))), seed=9, detector=detector, stamp=5 / 30.0)
    assert det.observation.present and not det.tracked
    assert np.linalg.norm(det.observation.position - truth.position) < 0.015


@pytest.mark.parametrize("pitch_deg", [-35.0, 0.0, 35.0])
def test_fist_turned_towards_or_away_from_the_camera_keeps_its_depth(pitch_deg):
    """The palm centre stays the same distance behind the curled fingers' front, so the depth follows the turn."""
    truth, det = _detect(Scene(hand=HandPose((0.0, -0.05, 0.8), _tilted(pitch_deg, 0.0, 0.0), openness=0.0)))
    assert det.observation.present
    assert abs(det.observation.position[2] - truth.position[2]) < 0.02  # a fixed offset is 36 mm off at +35 deg


def test_a_fist_seen_from_a_palm_centre_on_its_forearm_is_still_closed():
    # a wrong palm pick on the forearm (pointing at the camera) sees the fist far beyond it: a long reach, but
    # no fingers, so not an open hand
    import dataclasses

    from jaco_hand_teleop.camera.hand_model import wrist_point
    from jaco_hand_teleop.detection.candidate_segmentation import find_candidates
    from jaco_hand_teleop.detection.hand_detector import detector_depth_image
    from jaco_hand_teleop.detection.hand_parts import extract_hand_parts
    from jaco_hand_teleop.detection.openness_classifier import classify_openness
    from jaco_hand_teleop.detection.palm_pose import estimate_palm_pose
    cfg = DetectorConfig()
    hand = HandPose((0.0, -0.05, 0.8), openness=0.0)
    direction = np.array([0.1, 0.9, -0.42]) / np.linalg.norm([0.1, 0.9, -0.42])
    frame = render_scene(Scene(hand=hand, forearm_direction=tuple(direction)), CAM, np.random.default_rng(0),
                         with_rgb=False)
    image = detector_depth_image(frame.depth_mm, CAM, cfg)
    u, v = CAM.project(wrist_point(hand.position, hand.orientation) + 0.08 * direction)
    candidate = next(iter(find_candidates(image, CAM.fx, CAM.fy, cfg)))
    on_forearm = dataclasses.replace(candidate, centre=(int(v // cfg.coarse_step(CAM.fx)), int(u // cfg.coarse_step(CAM.fx))))
    parts = extract_hand_parts(image, on_forearm, np.sqrt(CAM.fx * CAM.fy), cfg)
    openness = classify_openness(parts, estimate_palm_pose(parts, CAM, cfg), CAM, cfg)
    assert openness.reach > cfg.open_reach and openness.finger_area < cfg.open_finger_area
    assert not openness.is_open
