"""One Euro filter, orientation smoother and open/closed hysteresis against analytic references."""
import math

import numpy as np
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.control.one_euro_filter import OneEuroFilter, smoothing_factor
from jaco_hand_teleop.control.open_close_hysteresis import OpenCloseHysteresis
from jaco_hand_teleop.control.orientation_smoother import OrientationSmoother


def test_smoothing_factor_matches_first_order_lowpass():
    # alpha = dt / (dt + tau), tau = 1 / (2 pi fc)
    dt, fc = 0.01, 2.0
    assert math.isclose(smoothing_factor(fc, dt), dt / (dt + 1.0 / (2 * math.pi * fc)))


def test_one_euro_with_zero_beta_is_an_exponential_step_response():
    f = OneEuroFilter(min_cutoff=1.0, beta=0.0, d_cutoff=1.0)
    dt = 1.0 / 30.0
    a = dt / (dt + 1.0 / (2 * math.pi))
    f(np.zeros(3), 0.0)
    for n in range(1, 31):
        y = f(np.ones(3), n * dt)
        np.testing.assert_allclose(y, 1.0 - (1.0 - a) ** n, rtol=1e-12)


def test_one_euro_beta_reduces_lag_when_moving():
    slow, fast = OneEuroFilter(1.0, 0.0, 1.0), OneEuroFilter(1.0, 10.0, 1.0)
    dt = 1.0 / 30.0
    for n in range(31):   # ramp at 0.3 m/s
        x = np.array([0.3 * n * dt, 0.0, 0.0])
        ys, yf = slow(x, n * dt), fast(x, n * dt)
    assert abs(yf[0] - x[0]) < 0.5 * abs(ys[0] - x[0])


def test_one_euro_ignores_repeated_timestamps():
    f = OneEuroFilter(1.0, 0.0, 1.0)
    f(np.zeros(3), 1.0)
    np.testing.assert_array_equal(f(np.ones(3), 1.0), np.zeros(3))


def test_orientation_smoother_moves_along_the_geodesic_and_converges():
    s = OrientationSmoother(min_cutoff=1.0, beta=0.0, d_cutoff=1.0)
    s(np.array([0.0, 0.0, 0.0, 1.0]), 0.0)
    goal = Rotation.from_rotvec([0.0, 0.0, 1.0])
    dt = 1.0 / 30.0
    a = dt / (dt + 1.0 / (2 * math.pi))
    for n in range(1, 200):
        r = s(goal.as_quat(), n * dt)
        if n <= 5:   # same decay as the scalar low-pass, about the same fixed axis
            np.testing.assert_allclose(r.as_rotvec(), [0.0, 0.0, 1.0 - (1.0 - a) ** n], atol=1e-12)
    assert (r.inv() * goal).magnitude() < 1e-6


def test_hysteresis_switches_after_n_frames_and_ignores_glitches():
    h = OpenCloseHysteresis(frames_to_switch=3, min_confidence=0.5)
    assert h.update(False, 1.0) and h.update(False, 1.0)     # two closed frames: still open
    assert h.update(True, 1.0)                                # a glitch back to open resets the count
    assert h.update(False, 1.0) and h.update(False, 1.0)
    assert not h.update(False, 1.0)                           # third consecutive closed frame: closed
    assert not h.update(True, 0.1) and not h.update(True, 0.1) and not h.update(True, 0.1)  # low confidence
