"""A stop keeps every joint off its limit margin: when a fast joint needs long to brake, a slow joint near its limit
must not coast along in proportion past its margin (fast Jaco: joint 1 at 3 rad/s, joint 2 at its stopping bound)."""
import numpy as np

from control_arms import JACO_HOME, fast_jaco_chain
from jaco_hand_teleop.config_loading import load_config
from jaco_hand_teleop.control.regulator_config import RegulatorConfig
from test_control_regulator import mounted_regulator

DT = 0.01


def test_a_slow_joint_near_its_limit_stops_before_its_margin_while_a_fast_one_brakes():
    chain = fast_jaco_chain()
    cfg = load_config(RegulatorConfig, {})
    reg = mounted_regulator(chain, cfg)
    margin, a = cfg.joint_limit_margin, cfg.joint_acceleration_limit
    slow = 0.3                                              # [rad/s] joint 2, towards its upper limit
    room = slow * DT + slow * slow / (2.0 * a)              # exactly its stopping bound at joint_acceleration_limit
    q = JACO_HOME.copy()
    q[1] = chain.upper[1] - margin - room
    command = np.array([3.0, slow, 0.0, 0.0, 0.0, 0.0])    # joint 1 (continuous) fast
    reg.command = command.copy()
    highest, t = q[1], 0.0
    for _ in range(200):                                    # no hand: the regulator stops the arm
        out = reg.step(q, None, t, command)
        command = out.joint_velocity
        q = q + command * DT
        highest, t = max(highest, q[1]), t + DT
    assert np.allclose(command, 0.0)
    # proportional braking alone would take joint 2 about 10 mrad past its margin here (measured)
    assert highest <= chain.upper[1] - margin + 1e-9, f"joint 2 {1e3 * (highest - chain.upper[1] + margin):.1f} " \
                                                      "mrad past its margin"
