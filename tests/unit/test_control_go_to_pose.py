"""Go-to-pose planning: the joint path reaches the pose (checked by FK), stays inside the joint limits, and no
joint exceeds its speed fraction or the acceleration limit (finite differences of the sampled path)."""
import numpy as np
import pytest

from control_arms import FAST_ARMS, JACO_HOME, jaco_chain
from jaco_hand_teleop.control.global_ik import GlobalIkSettings
from jaco_hand_teleop.control.go_to_pose import (GoToPoseError, plan_go_to_pose, trapezoid_duration,
                                                 trapezoid_progress)
from jaco_hand_teleop.control.iterative_ik import random_configuration
from jaco_hand_teleop.control.pose_error import pose_error

SETTINGS = GlobalIkSettings(time_budget=5.0)


@pytest.mark.parametrize("distance, speed, acceleration", [(1.0, 0.5, 2.0), (0.01, 0.5, 2.0), (2.0, 3.0, 10.0)])
def test_trapezoid_respects_speed_and_acceleration(distance, speed, acceleration):
    duration = trapezoid_duration(distance, speed, acceleration)
    t = np.linspace(0.0, duration, 20001)
    s = np.array([trapezoid_progress(x, duration, distance, acceleration) for x in t]) * distance
    v = np.diff(s) / np.diff(t)
    a = np.diff(v) / np.diff(t[1:])
    assert s[0] == 0.0 and s[-1] == pytest.approx(distance)
    assert np.all(v >= -1e-12) and np.max(v) <= speed * (1 + 1e-3)
    assert np.max(np.abs(a)) <= acceleration * 1.01
    # and it is the fastest such profile: the top speed is reached when the distance allows it
    if distance >= speed * speed / acceleration:
        assert np.max(v) == pytest.approx(speed, rel=1e-3)


@pytest.mark.parametrize("arm", ["jaco", "jaco_fast_joints", "xarm6", "panda_5dof"])
def test_planned_move_reaches_the_pose_within_every_limit(arm):
    chain = FAST_ARMS[arm]()
    rng = np.random.default_rng(11)
    start = random_configuration(chain, rng)
    target = chain.fk(random_configuration(chain, rng))
    fraction, acceleration = 0.5, 2.0
    move = plan_go_to_pose(chain, start, target, fraction, acceleration, SETTINGS, rng)
    times = np.array([0.0] + [t for t, _ in move.points])
    path = np.vstack([start] + [p for _, p in move.points])
    assert np.allclose(path[-1], move.goal)
    e = pose_error(target, chain.fk(move.goal))
    assert np.linalg.norm(e[:3]) <= 1e-3 and (chain.dof < 6 or np.linalg.norm(e[3:]) <= 0.01)
    assert np.all(path >= chain.lower - 1e-12) and np.all(path <= chain.upper + 1e-12)
    speed = np.abs(np.diff(path, axis=0)) / np.diff(times)[:, None]
    limits = np.where(np.isfinite(chain.velocity_limits), chain.velocity_limits, 2.0) * fraction
    assert np.all(speed <= limits * (1 + 1e-6))
    # segment speeds change by no more than the acceleration allows over a segment
    assert np.all(np.abs(np.diff(speed, axis=0)) <= acceleration * np.diff(times)[1:, None] * 1.05 + 1e-9)
    assert move.duration == pytest.approx(times[-1])


def test_unreachable_and_malformed_targets_are_refused_with_a_reason():
    chain = jaco_chain()
    rng = np.random.default_rng(0)
    far = chain.fk(JACO_HOME)
    far[:3, 3] = [2.5, 0.0, 0.3]
    with pytest.raises(GoToPoseError, match="no joint solution"):
        plan_go_to_pose(chain, JACO_HOME, far, 0.3, 2.0, GlobalIkSettings(time_budget=0.05), rng)
    sheared = chain.fk(JACO_HOME)
    sheared[:3, :3] *= 1.5
    with pytest.raises(GoToPoseError, match="not a rotation"):
        plan_go_to_pose(chain, JACO_HOME, sheared, 0.3, 2.0, SETTINGS, rng)
    with pytest.raises(GoToPoseError, match="speed fraction"):
        plan_go_to_pose(chain, JACO_HOME, chain.fk(JACO_HOME), 1.5, 2.0, SETTINGS, rng)


def test_already_there_is_an_empty_move():
    chain = jaco_chain()
    move = plan_go_to_pose(chain, JACO_HOME, chain.fk(JACO_HOME), 0.3, 2.0, SETTINGS, np.random.default_rng(0))
    assert move.duration == 0.0 and move.points == []
