"""Scene generation: random scenes keep their promises (within a wrist's ranges), the demo routine shows what its
phases say, and the ground truth follows the hand."""
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.camera.hand_scene import FACING_CAMERA, HandPose, Scene, random_scene, wrist_angles
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH
from jaco_hand_teleop.camera.primitives import HAND_PARTS, Part
from jaco_hand_teleop.camera.renderer import render_scene
from jaco_hand_teleop.camera.routine import routine_scene
from jaco_hand_teleop.control.scripted_hand_routine import ScriptedHandConfig

K = KINECT_V1_DEPTH


def test_facing_camera_means_palm_normal_towards_camera_and_fingers_up():
    rot = Rotation.from_quat(FACING_CAMERA).as_matrix()
    np.testing.assert_allclose(rot[:, 2], [0, 0, -1], atol=1e-12)   # palm normal -> camera
    np.testing.assert_allclose(rot[:, 0], [0, -1, 0], atol=1e-12)   # fingers up (optical y is down)


def test_random_scenes_keep_their_ranges():
    rng = np.random.default_rng(7)
    scenes = [random_scene(rng, distance=(0.5, 1.2), max_angle_deg=40.0, p_absent=0.1) for _ in range(600)]
    hands = [s.hand for s in scenes if s.hand is not None]
    assert 30 <= len(scenes) - len(hands) <= 90                     # p_absent 0.1 of 600: 60 +- 3.7 sigma
    z = np.array([h.position[2] for h in hands])
    assert z.min() >= 0.5 and z.max() <= 1.2
    uv = K.project(np.array([h.position for h in hands]))
    assert (uv >= -0.5).all() and (uv[:, 0] <= K.width - 0.5).all() and (uv[:, 1] <= K.height - 0.5).all()
    tilt = [np.degrees(np.arccos(-Rotation.from_quat(h.orientation).as_matrix()[2, 2])) for h in hands]
    assert max(tilt) <= 40.0 * np.sqrt(2) + 1e-6    # only rotations about x and y tilt the palm normal
    closed = np.mean([not h.is_open for h in hands])
    assert 0.4 < closed < 0.6


def test_truth_is_absent_when_palm_centre_leaves_the_image_or_range():
    assert not render_scene(Scene(hand=HandPose(position=(0.5, 0.0, 0.7))), noise=False).truth.present
    assert not render_scene(Scene(hand=HandPose(position=(0.0, 0.0, 0.35))), noise=False).truth.present
    truth = render_scene(Scene(hand=HandPose(position=(0.1, 0.05, 0.9), openness=0.0)), noise=False).truth
    assert truth.present and not truth.is_open
    assert (truth.u, truth.v) == (round(580 * 0.1 / 0.9 + 319.5), round(580 * 0.05 / 0.9 + 239.5))


@pytest.mark.parametrize("t, phase, hand", [(0.5, "absent", None), (1.5, "hold", "open"), (10.5, "fist", "closed"),
                                            (11.5, "open", "open"), (12.5, "leave", None)])
def test_routine_phases(t, phase, hand):
    routine = ScriptedHandConfig(start=(0.0, 0.0, 0.7), absent_time=1.0, hold_time=1.5, move_time=2.5,
                                 fist_time=1.0, loop=True)
    name, scene = routine_scene(t, routine)
    assert name == phase
    frame = render_scene(scene, noise=False)
    hand_pixels = np.isin(frame.labels, HAND_PARTS).sum()
    if hand is None:
        assert scene.hand is None and hand_pixels == 0 and not frame.truth.present
        assert (frame.labels == Part.TORSO).sum() > 5000     # the person is still there
    else:
        assert frame.truth.present and frame.truth.is_open == (hand == "open")
        assert hand_pixels > 2000


def _wrist_bend_deg(scene):
    """(extension, radial deviation) [deg] from the palm axes: u = elbow -> wrist in the palm frame."""
    palm = Rotation.from_quat(scene.hand.orientation).as_matrix()
    elbow_to_wrist = -np.asarray(scene.forearm_direction) / np.linalg.norm(scene.forearm_direction)
    ux, uy, uz = (float(palm[:, i] @ elbow_to_wrist) for i in range(3))
    return np.degrees(np.arctan2(uz, ux)), np.degrees(np.arctan2(-uy, ux))


def test_wrist_angles_of_known_poses():
    assert np.degrees(wrist_angles(FACING_CAMERA, (0.0, 0.6, 0.8))) == pytest.approx((53.13, 0.0), abs=0.01)
    assert np.degrees(wrist_angles(FACING_CAMERA, (0.0, 1.0, 0.0))) == pytest.approx((0.0, 0.0), abs=1e-9)
    # the hand turned 20 deg towards its thumb (image left: palm y = -x_cam) over a forearm straight down
    tilted = (Rotation.from_euler("z", -20, degrees=True) * Rotation.from_quat(FACING_CAMERA)).as_quat()
    assert Rotation.from_quat(tilted).as_matrix()[0, 0] < 0          # fingers lean to the image's left
    assert np.degrees(wrist_angles(tilted, (0.0, 1.0, 0.0))) == pytest.approx((0.0, 20.0), abs=1e-9)


def test_random_scenes_bend_the_wrist_only_within_its_ranges_and_keep_their_coverage():
    rng = np.random.default_rng(11)
    hands = [s for s in (random_scene(rng) for _ in range(400)) if s.hand is not None]
    bend = np.array([_wrist_bend_deg(s) for s in hands])
    assert bend[:, 0].min() >= -75.0 and bend[:, 0].max() <= 70.0      # flexion .. extension
    assert bend[:, 1].min() >= -35.0 and bend[:, 1].max() <= 20.0      # ulnar .. radial deviation
    # the benchmark's situations are still there: palm tilts near +/-40 deg about each camera axis, forearms from
    # 55 deg backwards to 45 deg towards the camera
    tilt = np.array([(Rotation.from_quat(s.hand.orientation) * Rotation.from_quat(FACING_CAMERA).inv())
                     .as_euler("xyz", degrees=True) for s in hands])
    assert (tilt.min(0) < -35).all() and (tilt.max(0) > 35).all()
    elevation = np.degrees([np.arctan2(s.forearm_direction[2], s.forearm_direction[1]) for s in hands])
    assert elevation.min() < -40 and elevation.max() > 50


def test_random_scenes_are_reproducible():
    # redrawn arm poses take a fixed pattern of draws: a seed gives the same set of scenes
    def scenes(seed):
        rng = np.random.default_rng(seed)
        return [random_scene(rng) for _ in range(50)]
    assert scenes(5) == scenes(5) and scenes(5) != scenes(6)


def test_random_scenes_keep_the_elbow_out_of_the_torso_and_the_torso_sometimes_close():
    # geometry from the scene itself: the rendered forearm primitive's far end against the torso ellipsoid
    from jaco_hand_teleop.camera.hand_scene import ELBOW_CLEARANCE, TORSO_SEMI_AXES, limb_primitives, torso_centre
    rng = np.random.default_rng(3)
    near_torsos = 0
    for _ in range(400):
        scene = random_scene(rng)
        if scene.hand is None:
            continue
        forearm = next(p for p in limb_primitives(scene) if p.part == Part.FOREARM)
        elbow = np.asarray(forearm.p1, float)
        offset = (elbow - np.asarray(torso_centre(scene))) / (np.array(TORSO_SEMI_AXES) + ELBOW_CLEARANCE)
        assert offset @ offset >= 1.0 - 1e-9
        near_torsos += scene.torso_depth_offset < 0.15
    assert near_torsos >= 20  # the torso at nearly the hand's depth stays covered
