"""Velocity scaling keeps the direction, margins stop only outward motion, acceleration and speed limits."""
import numpy as np

from jaco_hand_teleop.control.motion_limits import (cap_speed, limit_acceleration, outward_at_margin,
                                                     scale_to_velocity_limits)


def test_velocity_scaling_keeps_direction():
    qdot = np.array([2.0, -0.5, 0.1, 1.5])
    limits = np.array([0.6, 0.6, 0.8, 0.8])
    scaled, scale = scale_to_velocity_limits(qdot, limits)
    assert np.all(np.abs(scaled) <= limits + 1e-15)
    assert np.isclose(scaled @ qdot / (np.linalg.norm(scaled) * np.linalg.norm(qdot)), 1.0)
    assert np.isclose(scale, 0.3)   # joint 1 binds: 0.6 / 2.0
    within = np.array([0.1, 0.2, 0.3, 0.4])
    np.testing.assert_array_equal(scale_to_velocity_limits(within, limits)[0], within)


def test_margin_stops_only_outward_motion():
    lower, upper = np.array([-1.0, -1.0, -np.inf]), np.array([1.0, 1.0, np.inf])
    q = np.array([0.97, -0.97, 100.0])
    assert list(outward_at_margin(q, np.array([0.1, -0.1, 1.0]), lower, upper, 0.05)) == [True, True, False]
    assert list(outward_at_margin(q, np.array([-0.1, 0.1, -1.0]), lower, upper, 0.05)) == [False, False, False]


def test_speed_cap():
    v, s = cap_speed(np.array([0.3, 0.4, 0.0]), 0.15)
    assert np.isclose(np.linalg.norm(v), 0.15) and np.isclose(s, 0.3)


def test_acceleration_limit_scales_the_change():
    prev = np.array([1.0, 0.5])
    out = limit_acceleration(np.zeros(2), prev, max_acceleration=2.0, dt=0.01)
    np.testing.assert_allclose(out, prev * (1.0 - 0.02))     # joint 1 binds (0.02 rad/s per step)
    np.testing.assert_array_equal(limit_acceleration(np.array([1.01, 0.5]), prev, 2.0, 0.01), [1.01, 0.5])
