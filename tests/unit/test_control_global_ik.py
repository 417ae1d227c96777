"""Global IK (go-to-pose): reaches FK-generated targets from far starts inside the limits, stops at its budget,
reports unreachable targets as such, and returns continuous joints next to the start."""
import itertools

import numpy as np

from control_arms import JACO_HOME, arm_3dof_chain, arm_7dof_chain, jaco_chain
from jaco_hand_teleop.control.global_ik import GlobalIkSettings, nearest_equivalent, solve_global_ik
from jaco_hand_teleop.control.iterative_ik import random_configuration
from jaco_hand_teleop.control.pose_error import pose_error

GENEROUS = GlobalIkSettings(time_budget=5.0)


def inside(chain, q):
    return bool(np.all(q >= chain.lower) and np.all(q <= chain.upper))


def reached(chain, q, target, position_only=False):
    e = pose_error(target, chain.fk(q))
    return np.linalg.norm(e[:3]) <= 1e-3 and (position_only or np.linalg.norm(e[3:]) <= 0.01)


def test_random_targets_from_random_starts_on_a_6_and_a_7_dof_arm():
    for chain in (jaco_chain(), arm_7dof_chain()):
        rng = np.random.default_rng(3)
        solved = 0
        for _ in range(15):
            target = chain.fk(random_configuration(chain, rng))
            r = solve_global_ik(chain, target, random_configuration(chain, rng), GENEROUS, rng)
            assert inside(chain, r.q)
            if r.converged:
                assert reached(chain, r.q, target)  # checked by FK, not by the solver's own numbers
                solved += 1
        assert solved >= 14, f"{chain.tip_link}: {solved}/15"


def test_three_dof_arm_solves_position_only():
    chain = arm_3dof_chain()
    rng = np.random.default_rng(0)
    target = chain.fk(np.array([0.5, 0.4, 1.0]))
    target[:3, :3] = np.eye(3)                      # an orientation it cannot have: ignored under 6 DOF
    r = solve_global_ik(chain, target, np.array([0.0, 0.2, 0.6]), GENEROUS, rng)
    assert r.converged and reached(chain, r.q, target, position_only=True) and inside(chain, r.q)


def test_unreachable_target_is_reported_within_the_budget():
    chain = jaco_chain()
    target = chain.fk(JACO_HOME)
    target[:3, 3] = [3.0, 0.0, 0.5]                 # 3 m away: beyond the Jaco's 0.9 m reach
    ticks = itertools.count()
    clock = lambda: next(ticks) * 0.001             # a fake clock: 1 ms per reading
    r = solve_global_ik(chain, target, JACO_HOME, GlobalIkSettings(time_budget=0.02), np.random.default_rng(0),
                        clock=clock)
    assert not r.converged and r.position_error > 1.5
    assert inside(chain, r.q) and r.elapsed <= 0.05
    assert r.attempts >= 1


def test_the_start_is_tried_first_so_a_reachable_near_target_keeps_the_configuration():
    chain = jaco_chain()
    near = JACO_HOME + np.array([0.05, -0.05, 0.05, 0.1, -0.1, 0.1])
    r = solve_global_ik(chain, chain.fk(near), JACO_HOME, GENEROUS, np.random.default_rng(0))
    assert r.converged and r.attempts == 1
    assert np.max(np.abs(r.q - near)) < 0.05       # the nearby solution, not another branch


def test_continuous_joints_come_back_next_to_the_start():
    continuous = np.array([True, False, True])
    q = nearest_equivalent(np.array([7.0, 7.0, -6.0]), np.array([0.5, 0.0, 0.0]), continuous)
    assert np.allclose(q, [7.0 - 2 * np.pi, 7.0, -6.0 + 2 * np.pi])
    assert abs(q[0] - 0.5) <= np.pi and abs(q[2]) <= np.pi
