"""Velocity scaling keeps the direction; stopping bounds let a joint brake before its margin; the final command
limiter keeps every limit; acceleration and speed limits."""
import numpy as np
import pytest

from jaco_hand_teleop.control.motion_limits import (cap_speed, limit_acceleration, limit_command,
                                                     scale_to_velocity_limits, stopping_bounds)


def test_velocity_scaling_keeps_direction():
    qdot = np.array([2.0, -0.5, 0.1, 1.5])
    limits = np.array([0.6, 0.6, 0.8, 0.8])
    scaled, scale = scale_to_velocity_limits(qdot, limits)
    assert np.all(np.abs(scaled) <= limits + 1e-15)
    assert np.isclose(scaled @ qdot / (np.linalg.norm(scaled) * np.linalg.norm(qdot)), 1.0)
    assert np.isclose(scale, 0.3)   # joint 1 binds: 0.6 / 2.0
    within = np.array([0.1, 0.2, 0.3, 0.4])
    np.testing.assert_array_equal(scale_to_velocity_limits(within, limits)[0], within)


def _braking_travel(v, a, period):
    """Distance [rad] covered holding v for one period, then losing a·period per period until stopped."""
    travel = 0.0
    while v > 0.0:
        travel += v * period
        v -= a * period
    return travel


@pytest.mark.parametrize("a, period", [(2.0, 0.01), (10.0, 0.01), (0.5, 0.02)])
def test_a_joint_at_its_stopping_bound_can_brake_before_the_margin(a, period):
    lower, upper, margin = np.array([-1.0]), np.array([1.5]), 0.05
    for q in np.linspace(-1.5, 1.6, 157):
        lowest, highest = stopping_bounds(np.array([q]), lower, upper, margin, a, period)
        assert lowest[0] <= 0.0 <= highest[0]
        room = max(upper[0] - margin - q, 0.0)
        travel = _braking_travel(highest[0], a, period)                 # simulated, not the formula
        assert travel <= room + 1e-12
        assert travel >= room - highest[0] * period - 1e-12             # and not much more cautious than needed
        assert _braking_travel(-lowest[0], a, period) <= max(q - lower[0] - margin, 0.0) + 1e-12
    q_outside = np.array([1.6])                                         # past the margin: only inwards
    lowest, highest = stopping_bounds(q_outside, lower, upper, margin, a, period)
    assert highest[0] == 0.0 and lowest[0] < 0.0


def test_stopping_bounds_of_continuous_joints_are_infinite():
    lowest, highest = stopping_bounds(np.array([100.0]), np.array([-np.inf]), np.array([np.inf]), 0.05, 2.0, 0.01)
    assert lowest[0] == -np.inf and highest[0] == np.inf


def test_following_the_bound_never_needs_more_than_the_acceleration_limit():
    a, period, q, v = 2.0, 0.01, 0.0, 0.0
    lower, upper = np.array([-1.0]), np.array([1.0])
    for _ in range(2000):                        # accelerate towards the limit as fast as allowed
        highest = stopping_bounds(np.array([q]), lower, upper, 0.05, a, period)[1][0]
        new_v = min(v + a * period, highest)
        assert new_v >= v - a * period - 1e-12    # the bound falls at most a·period per period
        v = new_v
        q += v * period
        assert q <= upper[0] - 0.05 + 1e-12
    assert q > upper[0] - 0.05 - 1e-3             # and it does get there


def test_limit_command_keeps_every_limit_on_random_cases():
    rng = np.random.default_rng(3)
    for _ in range(500):
        n = 6
        jac = rng.normal(size=(6, n)) * rng.uniform(0.05, 1.0)
        previous = rng.uniform(-1, 1, n)
        desired = rng.uniform(-5, 5, n)
        lowest, highest = -rng.uniform(0.0, 3.0, n), rng.uniform(0.0, 3.0, n)
        command, scale = limit_command(desired, previous, lowest, highest, 2.0, 0.01, jac[:3], 0.15, jac[3:], 1.0)
        assert np.all(command >= lowest - 1e-12) and np.all(command <= highest + 1e-12)
        assert np.linalg.norm(jac[:3] @ command) <= 0.15 + 1e-12
        assert np.linalg.norm(jac[3:] @ command) <= 1.0 + 1e-12
        assert 0.0 < scale <= 1.0


def test_limit_command_keeps_the_acceleration_limit_when_the_caps_allow_it():
    jac = np.vstack([np.eye(3), np.zeros((3, 3))]) * 0.1
    previous, desired = np.array([0.5, 0.0, 0.0]), np.array([-0.5, 0.2, 0.0])
    command, scale = limit_command(desired, previous, -np.ones(3), np.ones(3), 2.0, 0.01, jac[:3], 0.15, jac[3:], 1.0)
    assert scale == 1.0 and np.max(np.abs(command - previous)) == pytest.approx(0.02)
    np.testing.assert_allclose(np.cross(command - previous, desired - previous), 0.0, atol=1e-15)  # same direction


def test_speed_cap():
    v, s = cap_speed(np.array([0.3, 0.4, 0.0]), 0.15)
    assert np.isclose(np.linalg.norm(v), 0.15) and np.isclose(s, 0.3)


def test_acceleration_limit_scales_the_change():
    prev = np.array([1.0, 0.5])
    out = limit_acceleration(np.zeros(2), prev, max_acceleration=2.0, dt=0.01)
    np.testing.assert_allclose(out, prev * (1.0 - 0.02))     # joint 1 binds (0.02 rad/s per step)
    np.testing.assert_array_equal(limit_acceleration(np.array([1.01, 0.5]), prev, 2.0, 0.01), [1.01, 0.5])
