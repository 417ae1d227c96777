"""The camera mount (camera_link in the base frame, optical frames below it) and the regulator's use of the camera
pose it is given: axes checked against REP 103 / the drivers' convention written out by hand."""
import os

import numpy as np
import pytest

from control_arms import JACO_HOME, jaco_chain
from jaco_hand_teleop.camera.camera_mount import (OPTICAL_IN_BODY, CameraMountConfig, mount_yaml, pose_from_xyz_rpy,
                                                  xyz_rpy_from_pose)
from jaco_hand_teleop.config_loading import load_config, load_yaml_section
from jaco_hand_teleop.control.regulator import Regulator
from jaco_hand_teleop.control.regulator_config import RegulatorConfig
from jaco_hand_teleop.control.teleop_status import TeleopState
from jaco_hand_teleop.hand_observation import HandObservation

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def test_optical_axes_below_camera_link_are_the_drivers():
    # optical x right = -y body (y is left), optical y down = -z body, optical z forward = +x body
    np.testing.assert_allclose(OPTICAL_IN_BODY[:3, :3], [[0, 0, 1], [-1, 0, 0], [0, -1, 0]], atol=1e-12)
    np.testing.assert_allclose(OPTICAL_IN_BODY[:3, 3], 0.0)


def test_pose_round_trips_through_xyz_rpy_and_the_written_yaml(tmp_path):
    body = pose_from_xyz_rpy((0.3, -0.2, 0.9), (0.1, 0.4, -2.0))
    xyz, rpy = xyz_rpy_from_pose(body)
    np.testing.assert_allclose(pose_from_xyz_rpy(xyz, rpy), body, atol=1e-12)
    mount = CameraMountConfig(xyz=tuple(xyz), rpy=tuple(rpy), optical_frames=("a_optical", "b_optical"))
    (tmp_path / "mount.yaml").write_text(mount_yaml(mount, "a note"))
    back = load_config(CameraMountConfig, load_yaml_section(str(tmp_path / "mount.yaml"), "camera_mount"))
    np.testing.assert_allclose(back.body_pose(), body, atol=1e-4)   # written to 0.1 mm / 0.1 mrad
    assert back.optical_frames == ("a_optical", "b_optical") and back.parent_frame == mount.parent_frame


def test_default_mount_is_outside_the_arm_and_faces_the_user_in_front_of_the_robot():
    mount = load_config(CameraMountConfig, load_yaml_section(os.path.join(REPO, "config", "camera_mount.yaml"),
                                                             "camera_mount"))
    assert mount == CameraMountConfig()   # the YAML and the declared defaults agree
    body = mount.body_pose()
    assert np.hypot(*body[:2, 3]) > 0.2   # not inside the arm's column (the Jaco's base is 0.1 m in radius)
    optical = body @ OPTICAL_IN_BODY
    np.testing.assert_allclose(optical[:3, 2], [1, 0, 0], atol=1e-9)   # looks forward (+x_base)
    np.testing.assert_allclose(optical[:3, 1], [0, 0, -1], atol=1e-9)  # image down = world down


def _hand(t, position):
    return HandObservation(stamp=t, present=True, position=np.asarray(position, float), confidence=1.0,
                           open_confidence=1.0)


def test_without_a_camera_pose_a_present_hand_stops_the_arm_and_says_why():
    reg = Regulator(jaco_chain(), load_config(RegulatorConfig, {}))
    reg.set_camera_pose(None, "no tf base -> cam2")
    out = reg.step(JACO_HOME, _hand(0.0, (0, 0, 0.8)), 0.0)
    assert out.state == TeleopState.ERROR and "cam2" in out.message and not out.joint_velocity.any()


@pytest.mark.parametrize("rpy, away_in_base", [
    ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0)),           # camera looking along +x_base
    ((0.0, 0.0, np.pi / 2), (0.0, 1.0, 0.0)),     # turned left: looking along +y_base
    ((0.0, np.pi / 2, 0.0), (0.0, 0.0, -1.0)),    # pitched down: looking at the floor
])
def test_the_tool_moves_along_the_camera_axis_it_is_given(rpy, away_in_base):
    chain = jaco_chain()
    reg = Regulator(chain, load_config(RegulatorConfig, {}))
    reg.set_camera_pose(pose_from_xyz_rpy((0.5, 0.5, 0.5), rpy) @ OPTICAL_IN_BODY)
    q, dt = JACO_HOME.copy(), 0.01
    for t in np.arange(0.0, 3.0, dt):   # hold still 0.7 s (engage), then 5 cm farther from the camera
        out = reg.step(q, _hand(t, (0.0, 0.0, 0.8 + (0.05 if t > 0.7 else 0.0))), t)
        q = q + out.joint_velocity * dt
        if t < 0.7:
            start = chain.fk(q)[:3, 3]
    moved = chain.fk(q)[:3, 3] - start
    np.testing.assert_allclose(moved, 0.025 * np.array(away_in_base), atol=1.5e-3)   # motion_scale 0.5
