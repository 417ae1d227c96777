"""Joystick dead zone and speed law: zero inside, continuous at the surface, monotonic, saturating."""
import numpy as np

from jaco_hand_teleop.control.joystick_speed_law import joystick_speed, joystick_velocity

R, RAMP, VMAX = 0.05, 0.10, 0.12


def test_zero_inside_the_sphere():
    for d in np.linspace(0.0, R, 20):
        assert joystick_speed(d, R, RAMP, VMAX) == 0.0
    np.testing.assert_array_equal(joystick_velocity(np.array([0.03, -0.02, 0.01]), R, RAMP, VMAX), np.zeros(3))


def test_continuous_at_the_surface_and_monotonic():
    eps = np.logspace(-9, -3, 7)
    speeds = [joystick_speed(R + e, R, RAMP, VMAX) for e in eps]
    assert speeds[0] < 1e-12                            # no step at the sphere's surface
    assert all(b > a for a, b in zip(speeds, speeds[1:]))
    dense = [joystick_speed(d, R, RAMP, VMAX) for d in np.linspace(0.0, 0.3, 3001)]
    assert np.all(np.diff(dense) >= 0.0)
    assert np.max(np.abs(np.diff(dense))) < 0.01 * VMAX  # no jump anywhere on a 0.1 mm grid


def test_saturates_at_max_speed_and_points_along_the_offset():
    offset = np.array([0.3, -0.4, 0.0])                 # 0.5 m: far outside
    v = joystick_velocity(offset, R, RAMP, VMAX)
    assert np.isclose(np.linalg.norm(v), VMAX)
    np.testing.assert_allclose(v / np.linalg.norm(v), offset / 0.5)
