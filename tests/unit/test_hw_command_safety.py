"""The shared safety layer: NaN rejection, URDF velocity/position limits and the command watchdog."""
import math

import numpy as np
import pytest

from hw_support import TEST_URDF, test_limits
from jaco_hand_teleop.errors import ModelError
from jaco_hand_teleop.urdf_model import parse_urdf
from jaco_hw_interface.command_safety import CommandSafety
from jaco_hw_interface.command_watchdog import CommandWatchdog
from jaco_hw_interface.robot_hw import CommandMode, HardwareState, JointCommand
from jaco_hw_interface.robot_limits import RobotLimits

PERIOD = 0.01


def _state(q):
    s = HardwareState.zeros(3, 1)
    s.arm_position = np.array(q, float)
    return s


def _safety(timeout=0.05):
    watchdog = CommandWatchdog(timeout)
    return CommandSafety(test_limits(), watchdog), watchdog


def _velocity(v, gripper=0.0):
    return JointCommand(CommandMode.VELOCITY, np.array(v, float), np.zeros(3), gripper)


def test_limits_come_from_the_urdf():
    limits = test_limits()
    assert limits.arm.names == ("shoulder", "elbow", "wrist")
    assert math.isinf(limits.arm.lower[0]) and limits.arm.continuous.tolist() == [True, False, False]
    assert limits.arm.velocity.tolist() == [1.0, 0.5, 0.8]
    assert limits.arm.upper[1] == 1.5 and limits.fingers.upper[0] == 1.2


def test_missing_joint_lists_the_movable_joints():
    with pytest.raises(ModelError, match="elbow.*wrist.*finger"):
        RobotLimits.from_urdf(parse_urdf(TEST_URDF), ("shoulder", "knee"), ("finger",))


def test_gripper_maps_linearly_onto_the_finger_range():
    limits = test_limits()
    assert limits.finger_positions(0.0)[0] == 0.0
    assert limits.finger_positions(0.25)[0] == pytest.approx(0.3)
    assert limits.finger_positions(7.0)[0] == pytest.approx(1.2)
    assert limits.closure([0.6]) == pytest.approx(0.5)


def test_fresh_command_within_limits_passes_through():
    safety, watchdog = _safety()
    watchdog.feed(1.0)
    cmd, report = safety.apply(_velocity([0.3, -0.2, 0.1], 0.5), _state([0, 0, 0]), 1.02, PERIOD)
    assert cmd.velocity.tolist() == pytest.approx([0.3, -0.2, 0.1]) and cmd.gripper == 0.5
    assert report == type(report)()


def test_velocity_is_scaled_to_the_urdf_limit_keeping_its_direction():
    safety, watchdog = _safety()
    watchdog.feed(0.0)
    # limits 1.0 and 0.5 rad/s: joint 2 is 10x too fast, so the whole vector is scaled by 1/10
    cmd, report = safety.apply(_velocity([5.0, -5.0, 0.0]), _state([0, 0, 0]), 0.0, PERIOD)
    assert cmd.velocity.tolist() == pytest.approx([0.5, -0.5, 0.0]) and report.velocity_clipped


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_velocity_commands_zero(bad):
    safety, watchdog = _safety()
    watchdog.feed(0.0)
    cmd, report = safety.apply(_velocity([0.2, bad, 0.1]), _state([0, 0, 0]), 0.0, PERIOD)
    assert cmd.velocity.tolist() == [0.0, 0.0, 0.0] and report.not_finite


def test_non_finite_gripper_keeps_the_last_valid_one():
    safety, watchdog = _safety()
    watchdog.feed(0.0)
    safety.apply(_velocity([0, 0, 0], 0.7), _state([0, 0, 0]), 0.0, PERIOD)
    cmd, report = safety.apply(_velocity([0, 0, 0], math.nan), _state([0, 0, 0]), 0.0, PERIOD)
    assert cmd.gripper == 0.7 and report.not_finite


def test_velocity_never_drives_past_a_position_limit_in_one_period():
    safety, watchdog = _safety()
    watchdog.feed(0.0)
    # elbow 2 mrad below its upper limit 1.5: at most 0.2 rad/s for 10 ms; wrist past its limit may only return
    cmd, report = safety.apply(_velocity([0.0, 0.5, 0.5]), _state([0.0, 1.498, 2.1]), 0.0, PERIOD)
    assert cmd.velocity[1] == pytest.approx(0.002 / PERIOD) and cmd.velocity[2] == 0.0 and report.position_clipped
    cmd, _ = safety.apply(_velocity([0.0, -0.5, -0.5]), _state([0.0, 1.498, 2.1]), 0.0, PERIOD)
    assert cmd.velocity.tolist() == pytest.approx([0.0, -0.5, -0.5])


def test_watchdog_zeroes_a_stale_command_and_counts_one_trip():
    safety, watchdog = _safety(timeout=0.05)
    watchdog.feed(1.0)
    times = np.round(np.arange(1.0, 1.2, PERIOD), 6)
    out = [safety.apply(_velocity([0.4, 0, 0]), _state([0, 0, 0]), t, PERIOD)[0].velocity[0] for t in times]
    moving = [t for t, v in zip(times, out) if v != 0.0]
    assert max(moving) == pytest.approx(1.04) and min(t for t, v in zip(times, out) if v == 0.0) == pytest.approx(1.05)
    assert watchdog.trips == 1


def test_position_command_is_clamped_and_rate_limited():
    safety, _ = _safety()
    request = JointCommand(CommandMode.POSITION, np.zeros(3), np.array([3.0, 9.0, 0.001]), 0.0)
    cmd, report = safety.apply(request, _state([0, 1.4, 0]), 0.0, PERIOD)
    # shoulder: far target, 1 rad/s * 10 ms; elbow: clamped to 1.5 then 0.5 rad/s * 10 ms; wrist: reached
    assert cmd.position.tolist() == pytest.approx([0.01, 1.405, 0.001])
    assert cmd.velocity.tolist() == pytest.approx([1.0, 0.5, 0.1]) and report.position_clipped and report.velocity_clipped
