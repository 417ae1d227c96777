"""The control cycle around a backend: commands, absurd commands refused, hold/resume, homing, trajectories, faults
and reconnection. References: the analytic acceleration ramp (a·T per period) and the URDF's limits."""
import math

import numpy as np
import pytest

from hw_support import ARM, IntegratingBackend, TEST_URDF, test_limits
from jaco_hand_teleop.errors import ConfigError
from jaco_hw_interface.hardware_loop import GOAL_TOLERANCE, HardwareLoop, LoopMode
from jaco_hw_interface.robot_hw import CommandError, CommandMode

PERIOD = 0.01
HOME = (0.5, -0.4, 1.0)
ACCELERATION = 10.0  # [rad/s^2]: a·T = 0.1 rad/s per period
LIMITS = np.array([1.0, 0.5, 0.8])  # [rad/s] the test arm's URDF velocity limits


def _loop(start=(0.0, 0.0, 0.0), home=HOME):
    backend = IntegratingBackend(test_limits(), TEST_URDF)
    backend.init({"start": start}, 0.0)
    return HardwareLoop(backend, watchdog_timeout=0.05, home=home, homing_speed_fraction=0.5,
                        reconnect_interval=1.0, acceleration_limit=ACCELERATION, absurd_velocity_factor=1.5), backend


def _lag(speed):
    """[rad] how far a joint following a moving position target at ``speed`` [rad/s] may trail it: the braking
    distance v·T + v²/(2a), plus the one period the target is sampled ahead."""
    return 2 * speed * PERIOD + speed ** 2 / (2 * ACCELERATION) + 1e-9


def _run(loop, t0, seconds, velocity=None):
    t = t0
    for _ in range(int(round(seconds / PERIOD))):
        t = round(t + PERIOD, 9)
        if velocity is not None:
            loop.command_velocity(velocity, t)
        result = loop.update(t, PERIOD)
    return t, result


def test_velocity_command_integrates_into_motion_after_the_ramp():
    loop, backend = _loop()
    _run(loop, 0.0, 1.0, velocity=[0.2, -0.1, 0.3])
    # the wrist's 0.3 rad/s is reached in 3 periods (0.1, 0.2, 0.3), the others in proportion: one period lost
    assert backend.state.arm_position.tolist() == pytest.approx(np.array([0.2, -0.1, 0.3]) * (1.0 - PERIOD))
    assert backend.command.velocity.tolist() == pytest.approx([0.2, -0.1, 0.3])


def test_commands_stop_then_the_arm_decelerates_at_the_limit_after_the_timeout():
    loop, backend = _loop()
    t, _ = _run(loop, 0.0, 0.5, velocity=[0.25, 0.0, 0.0])
    last_command = t
    t, _ = _run(loop, t, 0.2)
    after = [(round(w - last_command, 6), v[0]) for w, v, _ in backend.writes if w > last_command]
    # fresh for 50 ms, then 0.25 -> 0.15 -> 0.05 -> 0 rad/s (a·T = 0.1 rad/s per period)
    assert [v for dt, v in after if dt < 0.05] == pytest.approx([0.25] * 4)
    assert [v for dt, v in after if 0.05 <= dt < 0.08] == pytest.approx([0.15, 0.05, 0.0])
    assert all(v == 0.0 for dt, v in after if dt >= 0.07)
    assert loop.watchdog.trips == 1


@pytest.mark.parametrize("absurd", [[0.0, 1e9, 0.0], [1e300, 1e300, 1e300], [-1e9, 0.0, 0.0], [0.0, 0.0, 1.21]])
def test_absurd_velocity_commands_are_refused_naming_joint_limit_and_value(absurd):
    loop, backend = _loop()
    t, _ = _run(loop, 0.0, 0.3, velocity=[0.2, 0.0, 0.0])
    joint = int(np.argmax(np.abs(absurd) / LIMITS))
    with pytest.raises(CommandError, match=f"{ARM[joint]} at .* rad/s is more than 1.5 x its limit "
                                           f"{LIMITS[joint]:g} rad/s"):
        loop.command_velocity(absurd, t)
    assert loop.counters["rejected_commands"] == 1
    t, _ = _run(loop, t, 0.2)  # the refused command is not followed: the watchdog stops the arm
    assert backend.command.velocity.tolist() == [0.0, 0.0, 0.0]
    assert np.abs(np.array([v for _, v, _ in backend.writes])).max(axis=0) == pytest.approx([0.2, 0.0, 0.0])


def test_a_moderately_too_fast_command_is_scaled_as_a_whole():
    loop, backend = _loop()
    _run(loop, 0.0, 0.5, velocity=[0.7, 0.7, 0.0])  # elbow at 1.4 x its limit: accepted, scaled by 1/1.4
    assert backend.command.velocity.tolist() == pytest.approx([0.5, 0.5, 0.0])
    assert loop.counters["rejected_commands"] == 0


def test_hold_decelerates_at_the_limit():
    loop, backend = _loop()
    t, _ = _run(loop, 0.0, 0.3, velocity=[0.0, 0.0, 0.35])
    loop.hold()
    _run(loop, t, 0.1)
    assert [v[2] for _, v, _ in backend.writes[-10:-5]] == pytest.approx([0.25, 0.15, 0.05, 0.0, 0.0])


@pytest.mark.parametrize("bad", [[0.1, math.nan, 0.0], [0.1, 0.2], [0.1] * 4])
def test_bad_velocity_commands_are_refused_with_the_reason(bad):
    loop, _ = _loop()
    with pytest.raises(CommandError, match="NaN|expected 3 .*shoulder, elbow, wrist"):
        loop.command_velocity(bad, 0.0)
    assert loop.counters["rejected_commands"] == 1


def test_hold_stops_and_refuses_motion_until_resume():
    loop, backend = _loop()
    t, _ = _run(loop, 0.0, 0.1, velocity=[0.2, 0.0, 0.0])
    loop.hold()
    t, result = _run(loop, t, 0.02)
    assert result.mode is LoopMode.HOLDING and result.command.velocity.tolist() == [0, 0, 0]
    for refused in (lambda: loop.command_velocity([0.1, 0, 0], t), lambda: loop.home(t),
                    lambda: loop.command_gripper(1.0), lambda: loop.command_trajectory(ARM, [(1.0, [0, 0, 0])], t)):
        with pytest.raises(CommandError, match="on hold"):
            refused()
    loop.resume()
    t, result = _run(loop, t, 0.02)
    assert result.command.velocity.tolist() == [0, 0, 0]  # a command from before the hold does not come back
    _run(loop, t, 0.1, velocity=[0.2, 0.0, 0.0])
    assert backend.command.velocity[0] == pytest.approx(0.2)


def test_home_reaches_the_home_position_at_bounded_speed_then_stops():
    loop, backend = _loop(start=(0.0, 0.0, 0.0))
    duration = loop.home(0.0)
    # slowest joint: wrist, 1.0 rad at 0.5 * 0.8 rad/s = 2.5 s
    assert duration == pytest.approx(2.5)
    with pytest.raises(CommandError, match="trajectory is running"):
        loop.command_velocity([0.1, 0, 0], 0.0)
    t, _ = _run(loop, 0.0, 2.6)
    assert backend.state.arm_position.tolist() == pytest.approx(HOME, abs=GOAL_TOLERANCE)
    velocities = np.array([v for _, v, _ in backend.writes])
    assert np.all(np.abs(velocities) <= LIMITS * 0.5 * 1.05)  # the homing speed (closing the start's lag: < 5 %)
    assert np.abs(np.diff(velocities, axis=0)).max() <= ACCELERATION * PERIOD * (1 + 1e-6)
    assert loop.plan is None and backend.command.velocity.tolist() == [0, 0, 0]
    assert np.all(velocities[:, 2] >= 0.0)  # no overshoot: the wrist never comes back


def test_homing_turns_continuous_joints_the_short_way():
    loop, backend = _loop(start=(0.5 + 2 * math.pi - 0.1, -0.4, 1.0))
    assert loop.home(0.0) == pytest.approx(0.1 / 0.5)


def test_trajectory_in_any_joint_order_is_followed():
    loop, backend = _loop()
    loop.command_trajectory(["wrist", "shoulder", "elbow"], [(1.0, [0.3, 0.2, 0.1]), (2.0, [0.3, 0.4, 0.1])], 0.0)
    _run(loop, 0.0, 1.0)
    # the plan starts at the first cycle (0.01 s); at 1.0 s it is at (0.2, 0.1, 0.3), the arm trails it by at most
    # the braking distance of each joint's speed (0.2, 0.1, 0.3 rad/s)
    error = np.abs(backend.state.arm_position - [0.2, 0.1, 0.3])
    assert np.all(error <= [_lag(0.2), _lag(0.1), _lag(0.3)])
    _run(loop, 1.0, 1.2)
    assert backend.state.arm_position.tolist() == pytest.approx([0.4, 0.1, 0.3], abs=GOAL_TOLERANCE)


@pytest.mark.parametrize("points, reason", [
    ([(1.0, [0.0, 1.6, 0.0])], r"point 0 refused: elbow = 1.6 is outside \[-1.5, 1.5\]"),
    ([(1.0, [0.2, 0.0, 0.0]), (2.0, [0.2, 0.0, -100.0])], r"point 1 refused: wrist = -100 is outside \[-2, 2\]"),
    ([(1.0, [100.0, 0.0, 0.0])], r"reaching point 0 needs 100 rad/s on shoulder, its velocity limit is 1 rad/s"),
    ([(1.0, [0.0, 0.2, 0.0]), (1.2, [0.0, 0.4, 0.0])], r"reaching point 1 needs 1 rad/s on elbow, .* 0.5 rad/s")])
def test_trajectories_beyond_the_limits_are_refused_naming_joint_limit_and_value(points, reason):
    loop, _ = _loop()
    with pytest.raises(CommandError, match=reason):
        loop.command_trajectory(list(ARM), points, 0.0)
    assert loop.plan is None and loop.counters["rejected_commands"] == 1
    loop.command_trajectory(list(ARM), [(1.0, [1.0, 0.5, 0.8])], 0.0)  # exactly at every velocity limit: accepted


def test_a_home_outside_the_urdf_limits_is_a_config_error_naming_the_joint():
    with pytest.raises(ConfigError, match=r"home: elbow = 2 is outside \[-1.5, 1.5\]"):
        _loop(home=(0.0, 2.0, 0.0))


@pytest.mark.parametrize("names, points, reason", [
    (["shoulder", "elbow"], [(1.0, [0, 0])], "exactly the arm joints"),
    (list(ARM), [(1.0, [0, 0, math.nan])], "finite"),
    (list(ARM), [(1.0, [0, 0, 0]), (0.5, [0, 0, 0])], "strictly increasing"),
    (list(ARM), [], "no points")])
def test_bad_trajectories_are_refused(names, points, reason):
    loop, _ = _loop()
    with pytest.raises(CommandError, match=reason):
        loop.command_trajectory(names, points, 0.0)
    assert loop.plan is None


def test_fault_stops_then_reconnects_into_hold_without_moving():
    loop, backend = _loop()
    t, _ = _run(loop, 0.0, 0.1, velocity=[0.2, 0.0, 0.0])
    backend.fail_reads, backend.fail_reconnects = 1, 1
    t = round(t + PERIOD, 9)
    result = loop.update(t, PERIOD)
    assert result.mode is LoopMode.FAULT and "link lost" in result.fault
    assert backend.writes[-1][1].tolist() == [0, 0, 0]   # the stop written on the fault
    writes_at_fault = len(backend.writes)
    with pytest.raises(CommandError, match="hardware fault"):
        loop.resume()
    t, result = _run(loop, t, 0.99)     # before the first reconnection attempt: no device access
    assert len(backend.writes) == writes_at_fault and result.mode is LoopMode.FAULT
    t, result = _run(loop, t, 1.0)      # first attempt fails, the loop stays in FAULT
    assert result.mode is LoopMode.FAULT and "still no link" in loop.last_fault
    t, result = _run(loop, t, 1.0)      # the second succeeds: on hold, stopped
    assert result.mode is LoopMode.HOLDING and loop.counters == dict(rejected_commands=0, faults=1, reconnects=1)
    assert all(v.tolist() == [0, 0, 0] for _, v, _ in backend.writes[writes_at_fault:])


def test_shutdown_writes_a_stop_and_closes():
    loop, backend = _loop()
    _run(loop, 0.0, 0.1, velocity=[0.2, 0.1, 0.0])
    loop.shutdown(0.2)
    assert backend.writes[-1][1].tolist() == [0, 0, 0] and backend.closed


def test_a_trajectory_stamped_for_later_waits_still_and_a_past_stamp_starts_now():
    loop, backend = _loop()
    loop.command_trajectory(list(ARM), [(1.0, [0.5, 0.0, 0.0])], 0.0, start_time=2.0)
    _run(loop, 0.0, 1.9)
    assert backend.state.arm_position.tolist() == pytest.approx([0.0, 0.0, 0.0], abs=1e-9)  # held still
    assert all(not w[1].any() for w in backend.writes)
    _run(loop, 1.9, 0.6)  # to 2.5 s: half way through the plan that started at 2.0 s
    assert backend.state.arm_position[0] == pytest.approx(0.25, abs=_lag(0.5))
    _run(loop, 2.5, 0.7)
    assert backend.state.arm_position.tolist() == pytest.approx([0.5, 0.0, 0.0], abs=GOAL_TOLERANCE)

    loop.command_trajectory(list(ARM), [(1.0, [0.0, 0.0, 0.0])], 3.2, start_time=1.0)  # stamped in the past
    _run(loop, 3.2, 0.5)
    assert backend.state.arm_position[0] == pytest.approx(0.25, abs=_lag(0.5))  # from now on, no jump ahead
