"""Velocity IK on real chains: accuracy, direction-aware singularity slow-down, limit margins, null space, 3-DOF."""
import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from control_arms import IK_SETTINGS, JACO_HOME, arm_3dof_chain, arm_7dof_chain, jaco_chain
from jaco_hand_teleop.control.velocity_ik import inverse_condition, solve_velocity_ik, task_jacobian

SETTINGS = IK_SETTINGS


@pytest.fixture(scope="module")
def jaco():
    return jaco_chain()


def solve(chain, q, twist, settings=SETTINGS):
    return solve_velocity_ik(chain.jacobian, q, twist, chain.lower, chain.upper, chain.velocity_limits, settings)


def task_speed(chain, q, qdot):
    return np.linalg.norm(task_jacobian(chain.jacobian(q) @ np.eye(chain.dof), False, SETTINGS.orientation_length)
                          @ qdot)


def test_tracks_the_twist_away_from_singularities(jaco):
    twist = np.array([0.05, -0.03, 0.02, 0.1, 0.0, -0.1])
    r = solve(jaco, JACO_HOME, twist)
    np.testing.assert_allclose(jaco.jacobian(JACO_HOME) @ r.joint_velocity, twist, atol=1e-4)
    assert r.singularity_scale == 1.0 and not r.blocked_joints and r.velocity_scale == 1.0


def test_velocity_limits_scale_the_whole_vector(jaco):
    small = solve(jaco, JACO_HOME, np.array([0.01, 0.02, -0.01, 0.0, 0.05, 0.0])).joint_velocity
    big = solve(jaco, JACO_HOME, 100 * np.array([0.01, 0.02, -0.01, 0.0, 0.05, 0.0]))
    assert np.max(np.abs(big.joint_velocity) / jaco.velocity_limits) == pytest.approx(1.0)
    assert big.joint_velocity @ small / (np.linalg.norm(big.joint_velocity) * np.linalg.norm(small)) \
        == pytest.approx(1.0, abs=1e-9)


def _wrist_singularity(jaco):
    """q5 [rad] near 0 where the Jaco's wrist is singular (the measure's minimum), from the model itself."""
    def measure(q5):
        q = JACO_HOME.copy()
        q[4] = q5
        return inverse_condition(task_jacobian(jaco.jacobian(q), False, SETTINGS.orientation_length))
    return minimize_scalar(measure, bounds=(-0.5, 0.5), method="bounded").x, measure


def test_singularity_slow_down_is_monotonic_and_direction_aware(jaco):
    q5_star, measure = _wrist_singularity(jaco)
    assert measure(q5_star) < SETTINGS.singular_stop
    ratios, previous_measure = [], None
    for offset in np.linspace(0.8, 0.0, 81):       # approach the singularity from above, up to where the
        q = JACO_HOME.copy()                         # arm would have stopped already
        q[4] = q5_star + offset
        if measure(q[4]) < 0.5 * SETTINGS.singular_stop:
            break
        towards = jaco.jacobian(q) @ np.eye(6)[4] * -0.2      # the twist of turning joint 5 towards it
        r = solve(jaco, q, towards)
        ratios.append(task_speed(jaco, q, r.joint_velocity) / task_speed(jaco, q, np.eye(6)[4] * -0.2))
        m = measure(q[4])
        if m < SETTINGS.singular_slow:
            assert r.towards_singularity and r.singularity_scale < 1.0
        if previous_measure is not None:
            assert m <= previous_measure + 1e-12
        previous_measure = m
        away = solve(jaco, q, -towards)                      # the same twist reversed: leaves the singularity
        if m > SETTINGS.singular_stop:
            assert not away.towards_singularity and away.singularity_scale == 1.0
    assert ratios[0] == pytest.approx(1.0, abs=1e-3)           # far away: full speed
    assert all(b <= a + 1e-9 for a, b in zip(ratios, ratios[1:]))  # monotonic slow-down
    assert ratios[-1] == 0.0                                  # stopped at the singularity


def test_limit_margin_stops_only_outward_motion(jaco):
    q = JACO_HOME.copy()
    q[1] = jaco.upper[1] - 0.01                                # inside the 0.05 rad margin of joint 2's limit
    outward = jaco.jacobian(q) @ np.eye(6)[1] * 0.3
    r = solve(jaco, q, outward)
    assert r.joint_velocity[1] == 0.0 and r.blocked_joints == (1,)
    inward = solve(jaco, q, -outward)
    assert inward.joint_velocity[1] < 0.0 and not inward.blocked_joints
    np.testing.assert_allclose(jaco.jacobian(q) @ inward.joint_velocity, -outward, atol=1e-4)


def test_redundant_arm_centres_joints_in_the_null_space():
    arm = arm_7dof_chain()
    q = np.array([2.85, 0.6, -0.4, -1.2, 0.3, 0.8, 0.2])      # joint 1 close to its 2.967 rad limit
    r = solve(arm, q, np.zeros(6))
    np.testing.assert_allclose(arm.jacobian(q) @ r.joint_velocity, np.zeros(6), atol=1e-4)  # tool unmoved
    assert r.joint_velocity[0] < 0.0
    centre_distance = lambda x: np.sum((x / arm.upper) ** 2)   # symmetric limits: centre is 0
    assert centre_distance(q + 0.01 * r.joint_velocity) < centre_distance(q)
    twist = np.array([0.02, 0.0, -0.01, 0.0, 0.05, 0.0])      # and a task on top is still met
    np.testing.assert_allclose(arm.jacobian(q) @ solve(arm, q, twist).joint_velocity, twist, atol=1e-4)


def test_three_dof_arm_uses_the_position_only_task():
    arm = arm_3dof_chain()
    q = np.array([0.3, 0.5, 0.8])
    v = np.array([0.02, -0.01, 0.03])
    r = solve(arm, q, v)
    np.testing.assert_allclose(arm.jacobian(q)[:3] @ r.joint_velocity, v, atol=1e-5)
    assert r.manipulability > 0.0   # 3x3 task Jacobian: its condition number is defined
