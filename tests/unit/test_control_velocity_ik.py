"""Velocity IK on real chains: accuracy, the singular-value damping band (no stall, the reachable part followed),
position bounds, null space, 3-DOF and planar (rank-deficient) chains."""
import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from control_arms import FAST_ARMS, IK_SETTINGS, JACO_HOME, arm_3dof_chain, arm_7dof_chain, jaco_chain
from jaco_hand_teleop.control.velocity_ik import inverse_condition, solve_velocity_ik, task_jacobian, task_rank

SETTINGS = IK_SETTINGS


@pytest.fixture(scope="module")
def jaco():
    return jaco_chain()


def solve(chain, q, twist, lowest=None, highest=None, rank=None):
    n = chain.dof
    lowest = np.full(n, -np.inf) if lowest is None else lowest
    highest = np.full(n, np.inf) if highest is None else highest
    return solve_velocity_ik(chain.jacobian(q), q, np.asarray(twist, float), chain.lower, chain.upper, lowest,
                             highest, chain.velocity_limits, SETTINGS, rank)


def test_tracks_the_twist_away_from_singularities(jaco):
    twist = np.array([0.05, -0.03, 0.02, 0.1, 0.0, -0.1])
    r = solve(jaco, JACO_HOME, twist)
    np.testing.assert_allclose(jaco.jacobian(JACO_HOME) @ r.joint_velocity, twist, atol=1e-9)
    assert r.followed == pytest.approx(1.0) and not r.blocked_joints and r.velocity_scale == 1.0


def test_velocity_limits_scale_the_whole_vector(jaco):
    small = solve(jaco, JACO_HOME, [0.01, 0.02, -0.01, 0.0, 0.05, 0.0]).joint_velocity
    big = solve(jaco, JACO_HOME, 100 * np.array([0.01, 0.02, -0.01, 0.0, 0.05, 0.0]))
    assert np.max(np.abs(big.joint_velocity) / jaco.velocity_limits) == pytest.approx(1.0)
    assert big.joint_velocity @ small / (np.linalg.norm(big.joint_velocity) * np.linalg.norm(small)) \
        == pytest.approx(1.0, abs=1e-9)


def _wrist_singularity(jaco):
    """q5 [rad] near 0 where the Jaco's wrist is singular (the measure's minimum), found from the model itself."""
    def measure(q5):
        q = JACO_HOME.copy()
        q[4] = q5
        return inverse_condition(task_jacobian(jaco.jacobian(q), False, SETTINGS.orientation_length))
    return minimize_scalar(measure, bounds=(-0.5, 0.5), method="bounded", options={"xatol": 1e-10}).x, measure


def test_damping_near_a_singularity_is_smooth_and_never_a_stop(jaco):
    q5_star, measure = _wrist_singularity(jaco)
    assert measure(q5_star) < 1e-4
    length = SETTINGS.orientation_length
    followed, speeds = [], []
    for offset in np.linspace(1.2, 0.002, 240):        # approach the singularity from above
        q = JACO_HOME.copy()
        q[4] = q5_star + offset
        u, s, _ = np.linalg.svd(task_jacobian(jaco.jacobian(q), False, length))
        weak = 0.005 * np.concatenate([u[:3, -1], u[3:, -1] / length])   # the twist along the weakest direction
        r = solve(jaco, q, weak)
        realised = task_jacobian(jaco.jacobian(q), False, length) @ r.joint_velocity
        followed.append(realised @ u[:, -1] / 0.005)      # measured on the arm, not the solver's own figure
        speeds.append(np.max(np.abs(r.joint_velocity)))
        assert r.followed == pytest.approx(followed[-1], abs=1e-6)
        away = solve(jaco, q, -weak)                    # the reversed twist is damped alike: never stopped
        assert away.followed == pytest.approx(r.followed)
    band = SETTINGS.singular_band
    assert followed[0] == pytest.approx(1.0)                                # outside the band: exact
    assert all(b <= a + 1e-9 for a, b in zip(followed, followed[1:]))      # damping rises monotonically
    assert min(followed) > 0.0 and followed[-1] < 0.5                       # damped a lot, yet moving
    assert max(np.abs(np.diff(followed))) < 0.1                             # no jump (5 mrad steps)
    assert measure(q5_star + 1.2) > band and measure(q5_star + 0.002) < 0.2 * band
    # the joint speed stays bounded: at most 1/(2·damping) per unit of task speed, whatever the singular value
    largest = np.linalg.svd(task_jacobian(jaco.jacobian(JACO_HOME), False, length), compute_uv=False)[0]
    assert max(speeds) <= 1.1 * 0.005 / (2 * SETTINGS.damping_max * largest * np.sqrt(0.75))


def test_at_a_singularity_the_reachable_twist_is_still_followed(jaco):
    q5_star, _ = _wrist_singularity(jaco)
    q = JACO_HOME.copy()
    q[4] = q5_star
    rng = np.random.default_rng(0)
    for _ in range(20):
        twist = jaco.jacobian(q) @ rng.normal(size=6) * 0.1     # reachable from here by construction
        r = solve(jaco, q, twist)
        assert np.linalg.norm(jaco.jacobian(q) @ r.joint_velocity - twist) <= 1e-3 * np.linalg.norm(twist)


def test_the_arm_passes_through_a_wrist_singularity_without_stalling(jaco):
    """Closed loop (P on the pose error, perfect integration): a reference that turns joint 5 through the
    singularity is followed to its end."""
    q5_star, _ = _wrist_singularity(jaco)
    start, end = JACO_HOME.copy(), JACO_HOME.copy()
    start[4], end[4] = q5_star + 0.4, q5_star - 0.4
    start[3], end[3] = start[3] - 0.3, start[3] + 0.3
    q, dt = start.copy(), 0.01
    from jaco_hand_teleop.control.pose_error import pose_error
    for k in range(500):
        s = min(k / 300.0, 1.0)
        reference = jaco.fk(start + s * (end - start))
        r = solve(jaco, q, 4.0 * pose_error(reference, jaco.fk(q)))
        q = q + r.joint_velocity * dt
    error = pose_error(jaco.fk(end), jaco.fk(q))
    assert np.linalg.norm(error[:3]) < 1e-3 and np.linalg.norm(error[3:]) < 0.01


def test_a_joint_over_its_position_bound_is_held_there_and_the_others_take_over():
    arm = arm_7dof_chain()
    q = np.array([0.3, 0.6, -0.4, -1.2, 0.3, 0.8, 0.2])
    twist = arm.jacobian(q) @ np.eye(7)[0] * 0.3                # joint 1's motion
    highest = np.full(7, np.inf)
    highest[0] = 0.01                                          # joint 1 may move outwards at 0.01 rad/s only
    r = solve(arm, q, twist, highest=highest)
    assert r.joint_velocity[0] == pytest.approx(0.01) and r.blocked_joints == (0,)
    np.testing.assert_allclose(arm.jacobian(q) @ r.joint_velocity, twist, atol=1e-9)   # redundancy absorbs it
    inward = solve(arm, q, -twist, highest=highest)            # inwards the bound does not apply
    assert inward.joint_velocity[0] < -0.1 and not inward.blocked_joints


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
    np.testing.assert_allclose(arm.jacobian(q)[:3] @ r.joint_velocity, v, atol=1e-9)
    assert r.manipulability > 0.0   # 3x3 task Jacobian: its condition number is defined


@pytest.mark.parametrize("name, position_only, rank", [("jaco", False, 6), ("iiwa", False, 6),
                                                      ("panda_5dof", True, 3), ("pendulum5", True, 2)])
def test_task_rank_is_the_chains_actual_rank(name, position_only, rank):
    chain = FAST_ARMS[name]()
    assert task_rank(chain, position_only, SETTINGS.orientation_length) == rank


def test_planar_chain_follows_its_plane_and_drops_what_it_cannot_reach():
    arm = FAST_ARMS["pendulum5"]()                    # joints about x: the tool moves in the y-z plane
    q = np.array([0.3, -0.5, 0.7, 0.4, 0.0])
    rank = task_rank(arm, True, SETTINGS.orientation_length)
    r = solve(arm, q, [0.1, 0.03, -0.02], rank=rank)  # x is out of the plane
    np.testing.assert_allclose(arm.jacobian(q)[:3] @ r.joint_velocity, [0.0, 0.03, -0.02], atol=1e-9)
    assert r.manipulability > 0.01 and r.followed == pytest.approx(1.0)
