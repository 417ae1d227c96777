"""The shared safety layer: NaN rejection, URDF velocity/position limits, the acceleration limit of the executed
command, braking before position limits and targets, and the command watchdog. References: the analytic ramp
(a·T per period), brute-force integration of an ideal joint, and the URDF's numbers."""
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
ACCELERATION = 10.0  # [rad/s^2]
UNLIMITED = 1e9      # [rad/s^2] an acceleration limit that never binds, to test the other limits alone


def _state(q, v=(0.0, 0.0, 0.0)):
    s = HardwareState.zeros(3, 1)
    s.arm_position, s.arm_velocity = np.array(q, float), np.array(v, float)
    return s


def _safety(timeout=0.05, acceleration=UNLIMITED):
    watchdog = CommandWatchdog(timeout)
    return CommandSafety(test_limits(), watchdog, acceleration), watchdog


def _integrate(safety, request, q, steps):
    """An ideal joint group following the safe command for ``steps`` periods: (positions, velocities) per step."""
    q, v = np.array(q, float), np.zeros(3)
    qs, vs = [], []
    for i in range(steps):
        cmd, _ = safety.apply(request, _state(q, v), i * PERIOD, PERIOD)
        v = cmd.velocity
        q = q + v * PERIOD
        qs.append(q.copy())
        vs.append(v.copy())
    return np.array(qs), np.array(vs)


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
    safety, watchdog = _safety(acceleration=ACCELERATION)
    watchdog.feed(1.0)
    # the arm already moves at the requested velocity: no change, so the acceleration limit does not act either
    cmd, report = safety.apply(_velocity([0.3, -0.2, 0.1], 0.5), _state([0, 0, 0], [0.3, -0.2, 0.1]), 1.02, PERIOD)
    assert cmd.velocity.tolist() == pytest.approx([0.3, -0.2, 0.1]) and cmd.gripper == 0.5
    assert report == type(report)()


def test_velocity_is_scaled_to_the_urdf_limit_keeping_its_direction():
    safety, watchdog = _safety()
    watchdog.feed(0.0)
    # limits 1.0 and 0.5 rad/s: joint 2 is 10x too fast, so the whole vector is scaled by 1/10
    cmd, report = safety.apply(_velocity([5.0, -5.0, 0.0]), _state([0, 0, 0]), 0.0, PERIOD)
    assert cmd.velocity.tolist() == pytest.approx([0.5, -0.5, 0.0]) and report.velocity_clipped


def test_a_velocity_step_ramps_at_the_acceleration_limit_keeping_the_direction():
    safety, watchdog = _safety(acceleration=ACCELERATION)
    watchdog.feed(0.0)
    out = [safety.apply(_velocity([0.8, 0.4, 0.0]), _state([0, 0, 0]), 0.0, PERIOD)[0].velocity for _ in range(10)]
    # a·T = 0.1 rad/s per period on the joint that changes most, the others in proportion
    expected = [[min(0.1 * k, 0.8), min(0.05 * k, 0.4), 0.0] for k in range(1, 11)]
    assert np.array(out) == pytest.approx(np.array(expected))
    report = safety.apply(_velocity([0.0, 0.4, 0.0]), _state([0, 0, 0]), 0.0, PERIOD)[1]
    assert report.acceleration_limited and not report.velocity_clipped


def test_the_first_command_ramps_from_the_measured_velocity():
    safety, watchdog = _safety(acceleration=ACCELERATION)
    watchdog.feed(0.0)
    cmd, _ = safety.apply(_velocity([0.0, 0.0, 0.0]), _state([0, 0, 0], [0.5, 0.0, 0.0]), 0.0, PERIOD)
    assert cmd.velocity.tolist() == pytest.approx([0.4, 0.0, 0.0])
    safety.restart()  # after a fault: again from what the arm does
    cmd, _ = safety.apply(_velocity([0.0, 0.0, 0.0]), _state([0, 0, 0], [0.0, -0.3, 0.0]), 0.0, PERIOD)
    assert cmd.velocity.tolist() == pytest.approx([0.0, -0.2, 0.0])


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
    safety, watchdog = _safety(acceleration=ACCELERATION)
    watchdog.feed(0.0)
    # elbow 2 mrad below its upper limit 1.5, moving at 0.5 rad/s: slower than 0.2 rad/s for 10 ms; the wrist past
    # its limit may only return
    moving = [0.0, 0.5, 0.0]
    cmd, report = safety.apply(_velocity([0.0, 0.5, 0.5]), _state([0.0, 1.498, 2.1], moving), 0.0, PERIOD)
    assert 0.0 < cmd.velocity[1] <= 0.002 / PERIOD and cmd.velocity[2] == 0.0 and report.position_clipped
    safety.restart()
    cmd, _ = safety.apply(_velocity([0.0, -0.5, -0.5]), _state([0.0, 1.498, 2.1], [0, -0.5, -0.5]), 0.0, PERIOD)
    assert cmd.velocity.tolist() == pytest.approx([0.0, -0.5, -0.5])


def test_a_joint_at_full_speed_brakes_in_time_and_never_passes_its_limit():
    safety, watchdog = _safety(timeout=10.0, acceleration=ACCELERATION)
    watchdog.feed(0.0)
    qs, vs = _integrate(safety, _velocity([0.0, 0.5, -0.8]), [0.0, 1.3, -1.7], 200)
    # kept a·T²/2 (0.5 mrad) inside the elbow's and wrist's limits, for a backend that ramps between commands
    margin = 0.5 * ACCELERATION * PERIOD ** 2
    assert qs[:, 1].max() <= 1.5 - margin and qs[:, 2].min() >= -2.0 + margin
    assert qs[-1, 1] == pytest.approx(1.5 - margin, abs=1e-5) and qs[-1, 2] == pytest.approx(-2.0 + margin, abs=1e-5)
    assert np.abs(np.diff(vs, axis=0)).max() <= ACCELERATION * PERIOD * (1 + 1e-6)  # braked at the limit, no harder
    assert np.abs(vs).max(axis=0) == pytest.approx([0.0, 0.5, 0.8])


def test_watchdog_stop_decelerates_at_the_limit_and_counts_one_trip():
    safety, watchdog = _safety(timeout=0.05, acceleration=ACCELERATION)
    watchdog.feed(1.0)
    times = np.round(np.arange(1.0, 1.2, PERIOD), 6)
    out = [safety.apply(_velocity([0.4, 0, 0]), _state([0, 0, 0], [0.4, 0, 0]), t, PERIOD)[0].velocity[0]
           for t in times]
    # fresh until 1.04 s, then 0.4 rad/s falls by a·T = 0.1 rad/s per period: 0.3, 0.2, 0.1, 0 from 1.05 s
    assert out[:5] == pytest.approx([0.4] * 5) and out[5:9] == pytest.approx([0.3, 0.2, 0.1, 0.0])
    assert all(v == 0.0 for v in out[8:])
    assert watchdog.trips == 1


def test_position_command_is_clamped_and_rate_limited():
    safety, _ = _safety(acceleration=ACCELERATION)
    request = JointCommand(CommandMode.POSITION, np.zeros(3), np.array([3.0, 9.0, 0.001]), 0.0)
    cmd, report = safety.apply(request, _state([0, 1.4, 0], [1.0, 0.5, 0.0]), 0.0, PERIOD)
    # shoulder: far target, 1 rad/s * 10 ms; elbow: clamped to 1.5, at most 0.5 rad/s; wrist: 1 mrad away
    assert cmd.velocity[0] == pytest.approx(1.0) and cmd.velocity[1] == pytest.approx(0.5)
    assert 0.0 < cmd.velocity[2] <= 0.001 / PERIOD
    assert cmd.position == pytest.approx(np.array([0, 1.4, 0]) + cmd.velocity * PERIOD)
    assert report.position_clipped and report.velocity_clipped


def test_a_position_target_is_reached_without_overshoot_within_the_acceleration_limit():
    safety, _ = _safety(acceleration=ACCELERATION)
    target = np.array([1.0, 9.0, -0.3])  # the elbow's is beyond its limit 1.5
    qs, vs = _integrate(safety, JointCommand(CommandMode.POSITION, np.zeros(3), target, 0.0), [0, 0, 0], 400)
    margin = 0.5 * ACCELERATION * PERIOD ** 2  # kept inside the position limits (not inside targets)
    assert qs[:, 0].max() <= 1.0 and qs[:, 1].max() <= 1.5 - margin and qs[:, 2].min() >= -0.3
    assert qs[-1] == pytest.approx([1.0, 1.5 - margin, -0.3], abs=1e-6)
    assert np.abs(np.diff(np.vstack([np.zeros(3), vs]), axis=0)).max() <= ACCELERATION * PERIOD * (1 + 1e-6)
    assert np.all(np.abs(vs) <= np.array([1.0, 0.5, 0.8]) + 1e-12)
