"""The thesis's discrete loop pieces: criterion (5.32) by hand, error forms, convergence count, a Newton step."""
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from control_arms import JACO_HOME, jaco_chain
from jaco_hand_teleop.control.controllers import ProportionalController
from jaco_hand_teleop.control.thesis_loop import configuration_error, run_loop, steps_to_converge, thesis_criterion


def test_criterion_is_the_time_weighted_sum_as_printed():
    errors = np.zeros((3, 6))
    errors[0, 0] = 5.0               # k = 0 is not counted
    errors[1, :2] = [0.1, 0.2]       # k = 1: 100 * 1 * 0.05
    errors[2, 5] = 0.3               # k = 2: 100 * 2 * 0.09
    assert thesis_criterion(errors) == pytest.approx(5.0 + 18.0)


def test_error_forms():
    a = np.eye(4)
    b = np.eye(4)
    b[:3, :3] = Rotation.from_euler("xyz", [0.0, 0.0, 3.1]).as_matrix()
    a[:3, :3] = Rotation.from_euler("xyz", [0.0, 0.0, -3.1]).as_matrix()
    # about a single axis both forms agree and take the short way round (0.083 rad, not 6.2)
    np.testing.assert_allclose(configuration_error(a, b, "rpy")[3:], [0.0, 0.0, 2 * np.pi - 6.2], atol=1e-12)
    np.testing.assert_allclose(configuration_error(a, b, "rotation_vector")[3:], [0.0, 0.0, 2 * np.pi - 6.2],
                               atol=1e-12)
    with pytest.raises(ValueError, match="rotation_vector, rpy"):
        configuration_error(a, b, "quaternion")


def test_steps_to_converge_counts_from_the_last_excursion():
    e = np.zeros((6, 6))
    e[:, 0] = [0.1, 0.0, 0.01, 0.0, 0.0, 0.0]    # back out at step 2, inside from step 3 on
    assert steps_to_converge(e) == 3
    e[-1, 0] = 0.1
    assert steps_to_converge(e) == -1


def test_unit_gain_newton_step_converges_quadratically():
    jaco = jaco_chain()
    target = jaco.fk(JACO_HOME)
    target[:3, 3] += [0.0, 0.0, 0.05]
    trace = run_loop(jaco, JACO_HOME, target, ProportionalController(1.0), 4)
    err = np.linalg.norm(trace.true_errors[:, :3], axis=1)
    assert err[0] == pytest.approx(0.05)
    assert err[2] < 1e-3 and err[3] < 10 * err[2] ** 2   # Newton: e(k+1) ~ C e(k)^2
