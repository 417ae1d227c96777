"""P and the thesis's recursive PI (5.31), checked against an independent linear-filter reference."""
import numpy as np
import pytest
from scipy.signal import lfilter

from jaco_hand_teleop.control.controllers import ProportionalController, RecursivePIController, make_controller
from jaco_hand_teleop.errors import ConfigError

K_I, K_P = -0.2154, 0.3197


def test_pi_matches_the_recursive_formula():
    # u(i) = K_I u(i-1) + K_I (e(i) - e(i-1)) + K_P e(i)  <=>  U/E = ((K_I + K_P) - K_I z^-1) / (1 - K_I z^-1)
    rng = np.random.default_rng(1)
    errors = rng.normal(size=(40, 6))
    reference = lfilter([K_I + K_P, -K_I], [1.0, -K_I], errors, axis=0)
    pi = RecursivePIController(K_I, K_P)
    np.testing.assert_allclose([pi.update(e) for e in errors], reference, atol=1e-12)


def test_pi_first_steps_by_hand():
    pi = RecursivePIController(K_I, K_P)
    assert pi.update(np.array([1.0]))[0] == pytest.approx(K_I + K_P)                # 0.1043
    assert pi.update(np.array([1.0]))[0] == pytest.approx(K_I * (K_I + K_P) + K_P)  # 0.2972...


def test_pi_reset_and_antiwindup():
    pi = RecursivePIController(K_I, K_P)
    u0 = pi.update(np.array([2.0]))[0]
    pi.saturated(0.25)                     # only a quarter was applied: the recursion continues from that
    u1 = pi.update(np.array([2.0]))[0]
    assert u1 == pytest.approx(K_I * 0.25 * u0 + K_P * 2.0)
    pi.reset()
    assert pi.update(np.array([2.0]))[0] == pytest.approx(u0)


def test_p_is_proportional():
    np.testing.assert_allclose(ProportionalController(0.5).update(np.array([2.0, -4.0])), [1.0, -2.0])


def test_unknown_controller_lists_the_choices():
    with pytest.raises(ConfigError, match="'p', 'pi'|p, pi"):
        make_controller("pid", 1.0, K_I, K_P)
