"""The regulator's guarantees on the command it sends, on arms nobody here wrote and on fast joints (URDF
velocity limits 3-10 rad/s): random continuous reachable tool paths, hand samples at 30 Hz, regulator at 100 Hz,
perfect actuators. Checked on what was sent, measured with the chain's own Jacobian and joint positions:
0 steps over the tool speed caps, 0 over a joint velocity limit, 0 joint-limit-margin excursions, 0 NaN, and the
tool ends at the path's end. (The 80-paths-per-arm sweep is bench/bench_regulator_paths.py.)"""
import numpy as np
import pytest

from control_arms import FAST_ARMS
from jaco_hand_teleop.control.path_following_trial import random_joint_walk, run_trial, trial_config


@pytest.mark.parametrize("name", sorted(FAST_ARMS))
def test_every_limit_holds_on_what_is_sent_and_the_path_is_followed(name):
    chain = FAST_ARMS[name]()
    config = trial_config(chain)
    rng = np.random.default_rng(11)
    walk = random_joint_walk(chain, rng, segments=1, step=0.4)
    result = run_trial(chain, config, walk, settle_time=1.0)
    assert result.over_tool_speed == 0 and result.over_tool_angular_speed == 0
    assert result.over_joint_speed == 0 and result.limit_excursions == 0 and result.non_finite == 0
    assert result.max_tool_speed > 0.5 * config.tool_speed_cap      # the cap was approached, not avoided
    assert result.followed(), result


@pytest.mark.parametrize("name", ["iiwa"])
def test_joint_limits_hold_when_the_hand_pulls_a_joint_outwards(name):
    """A path that ends beyond a joint's margin (the walk is allowed up to the hard limit): the joint stops at
    its margin, the command never passes it, nothing else breaks."""
    chain = FAST_ARMS[name]()
    config = trial_config(chain)
    rng = np.random.default_rng(5)
    finite = np.flatnonzero(np.isfinite(chain.upper))
    walk = random_joint_walk(chain, rng, segments=1, step=0.3)
    end = walk.waypoints[-1].copy()
    end[finite[0]] = chain.upper[finite[0]]                      # drive the first limited joint onto its limit
    walk = type(walk)(np.array([walk.waypoints[0], end]), walk.durations * 2)
    result = run_trial(chain, config, walk, settle_time=1.0)
    assert result.limit_excursions == 0 and result.over_joint_speed == 0 and result.over_tool_speed == 0
    assert result.non_finite == 0
