"""Feedforward of the palm's velocity: a hand moving at constant speed is followed with far less lag than by the P
loop alone, and a step of the hand is not overshot (perfect actuator, 30 Hz camera, 100 Hz regulator, Jaco2)."""
import numpy as np
import pytest

from control_arms import JACO_HOME, jaco_chain
from jaco_hand_teleop.config_loading import load_config
from jaco_hand_teleop.control.regulator_config import RegulatorConfig
from jaco_hand_teleop.control.teleop_status import TeleopState
from test_control_regulator import PALM0, hand, mounted_regulator

DT, CAMERA = 0.01, 1.0 / 30.0
ENGAGED_BY = 1.0          # [s] the hand holds still until then (engage dwell 0.5 s)


def session(feedforward, palm_of_t, duration):
    """(times, tool positions [m, base], tool target positions) of a closed loop with the palm at ``palm_of_t``."""
    chain = jaco_chain()
    reg = mounted_regulator(chain, load_config(RegulatorConfig, {"feedforward": feedforward}))
    q = JACO_HOME.copy()
    times, tools, targets = [], [], []
    t = 0.0
    while t < duration:
        stamp = np.floor(t / CAMERA) * CAMERA
        out = reg.step(q, hand(stamp, palm_of_t(stamp), received=stamp), t)
        if t > ENGAGED_BY:
            assert out.state in (TeleopState.TRACKING, TeleopState.SINGULARITY), out.message
            times.append(t)
            tools.append(chain.fk(q)[:3, 3])
            targets.append(out.target_pose[:3, 3])
        q = q + out.joint_velocity * DT
        t += DT
    return np.array(times), np.array(tools), np.array(targets)


def ramp(speed):
    direction = np.array([1.0, 0.0, 0.0])    # optical x: to the user's side
    return lambda t: PALM0 + direction * speed * max(t - ENGAGED_BY, 0.0)


def test_a_moving_hand_is_followed_without_the_p_loops_lag():
    speed = 0.2                               # [m/s] palm = 0.1 m/s tool (motion_scale 0.5)
    errors = {}
    for feedforward in (False, True):
        times, tools, _ = session(feedforward, ramp(speed), ENGAGED_BY + 1.5)
        # the tool against where the hand asks it to be right now (not the sampled, filtered target)
        start = tools[0]
        wanted = start + np.outer(times - ENGAGED_BY, [0.0, -0.5 * speed, 0.0])   # optical x -> -y_base, x 0.5
        steady = times > ENGAGED_BY + 0.8
        errors[feedforward] = np.median(np.linalg.norm(tools[steady] - wanted[steady], axis=1))
    assert errors[False] > 0.015              # the P loop alone trails by v / (p_gain x rate) = 25 mm
    assert errors[True] < 0.4 * errors[False], errors


@pytest.mark.parametrize("step", [0.02, 0.05])
def test_a_step_of_the_hand_is_not_overshot(step):
    def palm(t):
        return PALM0 + (np.array([step, 0.0, 0.0]) if t >= ENGAGED_BY + 0.3 else 0.0)
    times, tools, targets = session(True, palm, ENGAGED_BY + 2.5)
    start, end = tools[0], targets[-1]
    direction = (end - start) / np.linalg.norm(end - start)
    progress = (tools - start) @ direction
    assert progress[-1] == pytest.approx(np.linalg.norm(end - start), abs=0.002)   # it gets there
    assert np.max(progress) <= np.linalg.norm(end - start) + 0.0005, \
        f"overshoot {1e3 * (np.max(progress) - np.linalg.norm(end - start)):.2f} mm"
