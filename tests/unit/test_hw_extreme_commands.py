"""Extreme commands driven into the PyBullet backend through the hardware loop, on the Jaco (slow joints) and on a
fast Jaco (its URDF with 6-8 rad/s limits), with gravity and the table: what the simulated arm does (its joint
velocities, and finite differences of its positions over their stamps) stays within the URDF velocity and position
limits, its acceleration stays near the configured limit, absurd commands are refused and the arm stops."""
import re

import numpy as np
import pytest

from jaco_description.model_paths import urdf_path
from jaco_hand_teleop.config_loading import load_config
from jaco_hand_teleop.urdf_model import parse_urdf
from jaco_hw_interface.hardware_loop import HardwareLoop
from jaco_hw_interface.jaco_defaults import JACO_ARM_JOINTS, JACO_FINGER_JOINTS, KINOVA_HOME
from jaco_hw_interface.pybullet_backend import PyBulletBackend, PyBulletConfig
from jaco_hw_interface.robot_hw import CommandError
from jaco_hw_interface.robot_limits import RobotLimits

PERIOD = 0.01
ACCELERATION = 15.0     # [rad/s^2]
SPEED_TOLERANCE = 1.01  # [-] measured / URDF limit
# [-] measured / configured acceleration: the physics steps (240 Hz) do not divide the 10 ms cycle, so second
# differences of positions sampled at 100 Hz see the ramp in 2- and 3-step pieces (measured up to 1.10 without
# contact); a contact stops the arm as hard as it stops, so contact runs check speeds only
ACCELERATION_TOLERANCE = 1.25


def _jaco_urdf(fast: bool) -> str:
    with open(urdf_path(), encoding="utf-8") as stream:
        text = stream.read()
    if fast:  # the big joints at 6 rad/s, the wrist at 8 rad/s (the Jaco's slow joints would hide overshoot),
        # with motors strong enough to brake that at the acceleration limit against gravity (5 x the Jaco's)
        text = re.sub(r'effort="30\.5" velocity="0\.628"', 'effort="150" velocity="6.0"', text)
        text = re.sub(r'effort="6\.8" velocity="0\.838"', 'effort="35" velocity="8.0"', text)
    return text


def _arm(fast=False, table=True):
    text = _jaco_urdf(fast)
    limits = RobotLimits.from_urdf(parse_urdf(text), JACO_ARM_JOINTS, JACO_FINGER_JOINTS)
    backend = PyBulletBackend(limits, text)
    backend.init(load_config(PyBulletConfig, dict(table=table)), 0.0)
    loop = HardwareLoop(backend, 0.05, KINOVA_HOME, 0.3, 1.0, acceleration_limit=ACCELERATION,
                        absurd_velocity_factor=1.5)
    return loop, backend, limits.arm


def _drive(loop, backend, command, seconds):
    """Run the loop for ``seconds``, sending ``command(t)`` (joint velocities or None) each cycle; returns the
    stamps, positions and velocities the backend measured and how many commands were refused."""
    t, stamps, positions, velocities, refused = 0.0, [], [], [], 0
    for _ in range(int(round(seconds / PERIOD))):
        t = round(t + PERIOD, 9)
        velocity = command(t)
        if velocity is not None:
            try:
                loop.command_velocity(velocity, t)
            except CommandError:
                refused += 1
        loop.update(t, PERIOD)
        stamps.append(backend.state.stamp)
        positions.append(backend.state.arm_position.copy())
        velocities.append(backend.state.arm_velocity.copy())
    return np.array(stamps), np.array(positions), np.array(velocities), refused


def _speed_ratio(limits, stamps, positions, velocities):
    """Max over samples of |measured velocity| / limit: reported, and by finite differences of the positions."""
    differences = np.diff(positions, axis=0) / np.diff(stamps)[:, None]
    return (float(np.max(np.abs(velocities) / limits.velocity)),
            float(np.max(np.abs(differences) / limits.velocity)))


def _acceleration(stamps, positions):
    """[rad/s^2] max |second difference| of the positions over their stamps."""
    velocity = np.diff(positions, axis=0) / np.diff(stamps)[:, None]
    return float(np.max(np.abs(np.diff(velocity, axis=0)) / np.diff(stamps)[1:, None]))


def _within_positions(limits, positions):
    return bool(np.all((positions >= limits.lower) & (positions <= limits.upper)))


def _scenarios(limits, seed=3):
    """(name, command(t), contact-free) of the most a producer can get accepted: 1.49 x the limits."""
    rng = np.random.default_rng(seed)
    top = 1.49 * limits.velocity
    single = np.zeros(limits.count)
    single[1] = top[1]
    return [
        ("all joints +max", lambda t: top, False),
        ("reversal every cycle", lambda t: top * (1 if int(round(t / PERIOD)) % 2 else -1), True),
        ("reversal every 0.2 s", lambda t: top * (1 if int(t / 0.2) % 2 else -1), True),
        ("random signs every cycle", lambda t: top * rng.choice([-1.0, 1.0], limits.count), True),
        ("joint 2 alone +max into the table", lambda t: single, False),
        ("joint 2 alone -max", lambda t: -single, False),
    ]


@pytest.mark.parametrize("fast", [False, True], ids=["jaco", "fast_jaco"])
def test_extreme_accepted_commands_keep_the_measured_joints_within_the_urdf_limits(fast):
    report = []
    for index, (name, command, contact_free) in enumerate(_scenarios(_arm(fast)[2])):
        loop, backend, limits = _arm(fast, table=not contact_free)
        stamps, positions, velocities, refused = _drive(loop, backend, command, 1.0)
        reported, differenced = _speed_ratio(limits, stamps, positions, velocities)
        report.append(f"{name}: speed/limit reported {reported:.4f}, from positions {differenced:.4f}")
        assert refused == 0, name
        assert reported <= SPEED_TOLERANCE and differenced <= SPEED_TOLERANCE, report[-1]
        assert _within_positions(limits, positions), name
        if contact_free:
            assert _acceleration(stamps, positions) <= ACCELERATION * ACCELERATION_TOLERANCE, name
    print("\n".join(report))


@pytest.mark.parametrize("fast", [False, True], ids=["jaco", "fast_jaco"])
@pytest.mark.parametrize("absurd", [1e9, 1e300, -1e9])
def test_absurd_velocity_commands_are_refused_and_the_moving_arm_stops(fast, absurd):
    loop, backend, limits = _arm(fast)
    cruise = 0.5 * limits.velocity * np.array([1, -1, 1, 1, -1, 1])

    def command(t):  # 0.5 s at half speed, then absurd commands, reversing on each cycle
        return cruise if t <= 0.5 else absurd * (1 if int(round(t / PERIOD)) % 2 else -1) * np.ones(limits.count)
    stamps, positions, velocities, refused = _drive(loop, backend, command, 1.2)
    assert refused == 70 and loop.counters["rejected_commands"] == 70
    reported, differenced = _speed_ratio(limits, stamps, positions, velocities)
    assert reported <= SPEED_TOLERANCE and differenced <= SPEED_TOLERANCE
    # the watchdog (50 ms) then the ramp down at the acceleration limit: at rest well before the end
    stop = 0.5 + 0.05 + float(np.max(np.abs(cruise))) / ACCELERATION + 2 * PERIOD
    assert np.abs(velocities[stamps > stop]).max() < 1e-3
    assert _acceleration(stamps, positions) <= ACCELERATION * ACCELERATION_TOLERANCE


@pytest.mark.parametrize("fast", [False, True], ids=["jaco", "fast_jaco"])
def test_even_an_unfiltered_absurd_command_cannot_make_the_simulation_overshoot(fast):
    """The backend's own guarantee, below the safety layer: 1e9 rad/s reversing every cycle written straight to
    the motors (as a broken safety layer would) still moves no joint faster than its limit."""
    loop, backend, limits = _arm(fast)
    stamps, positions, velocities = [], [], []
    for i in range(1, 101):
        t = i * PERIOD
        backend.read(t, PERIOD)
        stamps.append(t)
        positions.append(backend.state.arm_position.copy())
        velocities.append(backend.state.arm_velocity.copy())
        backend.command.velocity = np.full(limits.count, 1e9 * (1 if (i // 7) % 2 else -1))
        backend.write(t, PERIOD)
    reported, differenced = _speed_ratio(limits, np.array(stamps), np.array(positions), np.array(velocities))
    assert reported <= SPEED_TOLERANCE and differenced <= SPEED_TOLERANCE
    assert backend.clamps > 0  # the guarantee was needed: the motors alone overshoot


@pytest.mark.parametrize("fast", [False, True], ids=["jaco", "fast_jaco"])
def test_a_trajectory_far_outside_the_limits_is_refused_and_a_fast_feasible_one_is_followed_within_them(fast):
    loop, backend, limits = _arm(fast, table=False)
    q0 = backend.state.arm_position.copy()
    with pytest.raises(CommandError, match="j2n6s300_joint_2 = 102.92.* is outside"):
        loop.command_trajectory(list(limits.names), [(1.0, list(q0 + [0, 100, 0, 0, 0, 0]))], 0.0)
    with pytest.raises(CommandError, match="needs 100 rad/s on j2n6s300_joint_1"):
        loop.command_trajectory(list(limits.names), [(1.0, list(q0 + [100, 0, 0, 0, 0, 0]))], 0.0)
    # every joint at exactly its velocity limit for 0.4 s, towards joint 2's and 3's limits and beyond them
    goal = q0 + 0.4 * limits.velocity
    goal[1:3] = np.minimum(goal[1:3], limits.upper[1:3])
    loop.command_trajectory(list(limits.names), [(0.4, list(goal))], 0.0)
    stamps, positions, velocities, _ = _drive(loop, backend, lambda t: None, 1.5)
    reported, differenced = _speed_ratio(limits, stamps, positions, velocities)
    assert reported <= SPEED_TOLERANCE and differenced <= SPEED_TOLERANCE
    assert _within_positions(limits, positions)
    assert positions[-1] == pytest.approx(goal, abs=2e-3)
    assert _acceleration(stamps, positions) <= ACCELERATION * ACCELERATION_TOLERANCE
