"""The regulator step in closed loop with an ideal joint integrator: sign convention, engage and clutch, stops,
NaN safety, speed cap, gripper, joystick, 3-DOF arms and the config file."""
import os
import weakref

import numpy as np
import pytest

from control_arms import JACO_HOME, arm_3dof_chain, jaco_chain
from jaco_hand_teleop.camera.camera_mount import OPTICAL_IN_BODY, CameraMountConfig
from jaco_hand_teleop.config_loading import load_config, load_yaml_section
from jaco_hand_teleop.control.keep_out_config import KeepOutConfig, split_keep_out
from jaco_hand_teleop.control.regulator import Regulator
from jaco_hand_teleop.control.regulator_config import RegulatorConfig
from jaco_hand_teleop.control.teleop_status import TeleopState
from jaco_hand_teleop.errors import ConfigError
from jaco_hand_teleop.hand_observation import HandObservation
from jaco_hand_teleop.msg import TeleopStatus

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DT = 0.01
PALM0 = np.array([0.0, 0.0, 0.8])   # [m, optical frame] hand 0.8 m in front of the camera
HAND_SPEED = 1.0                    # [m/s] the test hand moves to each new position at this speed (no hand jumps)
_hand_at = weakref.WeakKeyDictionary()   # regulator -> where run() last put the test hand


def mounted_regulator(chain, cfg):
    """A regulator with the camera at the default mount of config/camera_mount.yaml (facing the user)."""
    reg = Regulator(chain, cfg)
    mount = load_config(CameraMountConfig, load_yaml_section(os.path.join(REPO, "config", "camera_mount.yaml"),
                                                              "camera_mount"))
    reg.set_camera_pose(mount.body_pose() @ OPTICAL_IN_BODY)
    return reg


def hand(t, position=PALM0, **kw):
    fields = dict(stamp=t, present=True, position=np.asarray(position, float), confidence=1.0, open_confidence=1.0)
    fields.update(kw)
    return HandObservation(**fields)


@pytest.fixture(scope="module")
def jaco():
    return jaco_chain()


def run(chain, reg, q, palm_of_t, t0, t1, **kw):
    """Integrate q with the regulator's command from t0 to t1 [s], the hand moving towards ``palm_of_t`` at up to
    ``HAND_SPEED``; returns (q, outputs)."""
    outputs = []
    for t in np.arange(t0, t1, DT):
        wanted = np.asarray(palm_of_t(t), float)
        at = _hand_at.get(reg, wanted)
        step = wanted - at
        palm = at + step * min(1.0, HAND_SPEED * DT / max(float(np.linalg.norm(step)), 1e-12))
        _hand_at[reg] = palm
        out = reg.step(q, hand(t, palm, **kw), t)
        outputs.append(out)
        q = q + out.joint_velocity * DT
    return q, outputs


def engaged(chain, cfg=None):
    reg = mounted_regulator(chain, cfg or load_config(RegulatorConfig, {}))
    q = JACO_HOME.copy() if chain.dof == 6 else np.array([0.3, 0.5, 0.8])
    q, outs = run(chain, reg, q, lambda t: PALM0, 0.0, 0.7)
    assert outs[-1].state == TeleopState.TRACKING
    return reg, q


def test_states_match_the_message_constants():
    for state in TeleopState:
        assert getattr(TeleopStatus, state.name) == state.value


@pytest.mark.parametrize("move_optical, expected_base", [
    # The camera faces the user, who faces the robot's front from +x_base, looking along -x_base.
    # user's right = facing x up = (-x) x z = +y_base; the camera sees that side of the user on its image
    # left (-x optical). Up is -y optical; towards the camera (and the robot) is -z optical.
    ((-0.1, 0.0, 0.0), (0.0, 1.0, 0.0)),    # hand to the user's right -> tool to the user's right
    ((0.0, -0.1, 0.0), (0.0, 0.0, 1.0)),    # hand up -> tool up
    ((0.0, 0.0, -0.1), (-1.0, 0.0, 0.0)),   # hand pushed towards the robot -> tool away from the user
])
def test_tool_moves_the_way_the_user_expects(jaco, move_optical, expected_base):
    reg, q = engaged(jaco)
    start = jaco.fk(q)
    q, _ = run(jaco, reg, q, lambda t: PALM0 + np.array(move_optical), 0.7, 3.0)
    moved = jaco.fk(q)[:3, 3] - start[:3, 3]
    np.testing.assert_allclose(moved, 0.05 * np.array(expected_base), atol=1e-3)   # motion_scale 0.5 x 0.1 m
    rotation_left = np.linalg.norm(jaco.fk(q)[:3, :3] - start[:3, :3])
    assert rotation_left < 1e-3                                                       # orientation held


def test_engage_needs_a_still_hand_for_the_dwell_time(jaco):
    reg = mounted_regulator(jaco, load_config(RegulatorConfig, {}))
    _, outs = run(jaco, reg, JACO_HOME, lambda t: PALM0 + [0.03 * np.sin(8 * t), 0.0, 0.0], 0.0, 2.0)
    assert all(o.state == TeleopState.ENGAGING and not o.joint_velocity.any() for o in outs)
    _, outs = run(jaco, reg, JACO_HOME, lambda t: PALM0, 2.0, 2.7)
    first = next(i for i, o in enumerate(outs) if o.state == TeleopState.TRACKING)
    assert first * DT == pytest.approx(0.5, abs=0.15)   # dwell 0.5 s (+ filter settling of the moving hand)


def test_stale_input_slows_at_a_gap_and_is_a_loss_later(jaco):
    """The detector stops (the same observation keeps coming every 10 ms before): beyond the gap (1.25 camera
    periods) the arm decelerates at stop_deceleration while the state stays tracking; beyond the loss time
    (6 periods) the state is hand_lost."""
    reg, q = engaged(jaco)
    q, outs = run(jaco, reg, q, lambda t: PALM0 + [-0.2, 0.0, 0.0], 0.7, 0.9)
    moving = outs[-1].joint_velocity
    assert np.linalg.norm(moving) > 0.05
    last_stamp, cfg = np.arange(0.7, 0.9, DT)[-1], reg.config   # the last observation run() gave
    speeds, states, messages = [], [], []
    for t in np.arange(0.9, 1.5, DT):
        out = reg.step(q, hand(last_stamp, PALM0 + [-0.2, 0.0, 0.0]), t)
        q = q + out.joint_velocity * DT
        speeds.append(np.max(np.abs(out.joint_velocity)))
        states.append(out.state)
        messages.append(out.message)
    ages = np.arange(0.9, 1.5, DT) - last_stamp
    gap, lost = 1.25 * DT, 6 * DT                      # the observations came every 10 ms (the period's floor)
    late = ages > gap + 1e-9
    stale = ages > lost + 1e-9
    assert all(s == TeleopState.TRACKING and "slowing" in m
               for s, m, a in zip(states, messages, ages) if gap + 1e-9 < a <= lost)
    assert all(s == TeleopState.HAND_LOST for s in np.array(states)[stale])
    assert len(set(np.array(messages)[stale])) == 1        # one message while lost: no status per cycle
    late_speeds = np.array(speeds)[late]
    assert np.all(np.diff(late_speeds) <= 1e-12)                     # decelerating, never speeding up
    stop_time = max(speeds) / cfg.stop_deceleration            # from the fastest joint at its fastest
    assert np.all(late_speeds[ages[late] > gap + stop_time + DT] == 0.0)


@pytest.mark.parametrize("bad", ["hand_nan", "hand_inf_stamp", "q_nan", "now_nan", "q_missing"])
def test_nan_input_never_gives_nan_output(jaco, bad):
    reg, q = engaged(jaco)
    q, _ = run(jaco, reg, q, lambda t: PALM0 + [-0.2, 0.0, 0.0], 0.7, 0.8)
    for i in range(30):
        t = 0.8 + i * DT
        h = hand(t)
        if bad == "hand_nan":
            h = hand(t, [np.nan, 0.0, 0.8])
        if bad == "hand_inf_stamp":
            h = hand(np.inf)
        q_in = {"q_nan": np.full(6, np.nan), "q_missing": None}.get(bad, q)
        out = reg.step(q_in, h, np.nan if bad == "now_nan" else t)
        assert np.all(np.isfinite(out.joint_velocity))
        assert out.state in (TeleopState.ERROR, TeleopState.HAND_LOST) or "slowing down" in out.message
    assert not out.joint_velocity.any()   # and it came to a stop


def test_missing_joint_state_is_idle_at_start_a_gap_then_an_error(jaco):
    """Stale joint states (None) stop the arm; the state says so only after joint_state_lost_after (0.5 s)."""
    reg = mounted_regulator(jaco, load_config(RegulatorConfig, {}))
    out = reg.step(None, hand(0.0), 0.0)
    assert out.state == TeleopState.IDLE and "waiting" in out.message and not out.joint_velocity.any()
    reg, q = engaged(jaco)
    outs = [reg.step(None, hand(t), t) for t in np.arange(0.71, 1.3, DT)]
    gap = [o for o, t in zip(outs, np.arange(0.71, 1.3, DT)) if t - 0.71 <= 0.5 - 1e-9]
    assert all(o.state == TeleopState.TRACKING and o.message == "joint states late: slowing down" for o in gap)
    assert outs[-1].state == TeleopState.ERROR and not outs[-1].joint_velocity.any()


def test_tool_speed_never_exceeds_the_cap(jaco):
    reg, q = engaged(jaco)
    for t in np.arange(0.7, 2.0, DT):
        out = reg.step(q, hand(t, PALM0 + [-0.3, -0.2, -0.2]), t)
        assert np.linalg.norm(jaco.jacobian(q)[:3] @ out.joint_velocity) <= reg.config.tool_speed_cap + 1e-6
        q = q + out.joint_velocity * DT


def test_hand_lost_then_reengage_recentres(jaco):
    reg, q = engaged(jaco)
    q, _ = run(jaco, reg, q, lambda t: PALM0 + [-0.1, 0.0, 0.0], 0.7, 2.0)
    back = 2.0 + reg.config.reacquire_time + 0.2          # gone for longer than the reacquire time
    for t in np.arange(2.0, back, DT):
        out = reg.step(q, HandObservation.absent(t), t)
        q = q + out.joint_velocity * DT
    assert out.state == TeleopState.HAND_LOST and not out.joint_velocity.any()
    before = jaco.fk(q)[:3, 3]
    elsewhere = PALM0 + [0.15, 0.1, 0.1]                  # the hand comes back somewhere else
    q, outs = run(jaco, reg, q, lambda t: elsewhere, back, back + 1.5)
    assert outs[-1].state == TeleopState.TRACKING
    np.testing.assert_allclose(jaco.fk(q)[:3, 3], before, atol=2e-3)   # no jump: re-centred on the tool


def test_a_short_dropout_resumes_the_same_engagement(jaco):
    """A hand missing for less than reacquire_time (dropped frames) stops the arm, then tracking resumes towards
    the same target: no re-centring, so the tool ends where the palm displacement since engage says."""
    reg, q = engaged(jaco)
    engage_tool = jaco.fk(q)[:3, 3]
    offset = np.array([-0.1, 0.0, 0.0])
    q, _ = run(jaco, reg, q, lambda t: PALM0 + offset, 0.7, 0.9)
    for t in np.arange(0.9, 0.9 + 0.5 * reg.config.reacquire_time, DT):
        out = reg.step(q, HandObservation.absent(t), t)
        q = q + out.joint_velocity * DT
    assert out.state == TeleopState.HAND_LOST
    t_back = 0.9 + 0.5 * reg.config.reacquire_time
    q, outs = run(jaco, reg, q, lambda t: PALM0 + offset, t_back, t_back + 4.0)
    assert all(o.state != TeleopState.ENGAGING for o in outs)     # no dwell: it did not re-engage
    expected = engage_tool + reg.mapping.displacement(offset)
    np.testing.assert_allclose(jaco.fk(q)[:3, 3], expected, atol=3e-3)


def test_fist_closes_the_gripper_after_the_hysteresis(jaco):
    reg, q = engaged(jaco)
    assert reg.step(q, hand(0.70), 0.70).gripper == 0.0
    grips = [reg.step(q, hand(t, is_open=False), t).gripper for t in (0.71, 0.72, 0.73, 0.74)]
    assert grips == [0.0, 0.0, 1.0, 1.0]


def test_joystick_dead_zone_and_direction(jaco):
    cfg = load_config(RegulatorConfig, {"mode": "joystick"})
    reg = mounted_regulator(jaco, cfg)
    q, outs = run(jaco, reg, JACO_HOME.copy(), lambda t: PALM0, 0.0, 0.7)
    assert outs[-1].state == TeleopState.JOYSTICK
    start = jaco.fk(q)[:3, 3]
    q, outs = run(jaco, reg, q, lambda t: PALM0 + [-0.04, 0.0, 0.0], 0.7, 1.5)   # inside the 5 cm sphere
    np.testing.assert_allclose(jaco.fk(q)[:3, 3], start, atol=1e-4)
    q, outs = run(jaco, reg, q, lambda t: PALM0 + [-0.2, 0.0, 0.0], 1.5, 2.5)     # outside: user's right
    moved = jaco.fk(q)[:3, 3] - start
    assert moved[1] > 0.05 and np.linalg.norm(moved[[0, 2]]) < 0.05 * moved[1]
    v = jaco.jacobian(q)[:3] @ outs[-1].joint_velocity
    assert np.linalg.norm(v) == pytest.approx(cfg.joystick_max_speed, rel=0.02)


def test_three_dof_arm_tracks_position_only():
    arm = arm_3dof_chain()
    cfg = load_config(RegulatorConfig, {"urdf": "unused", "base_link": "base", "tip_link": "tool"})
    reg, q = engaged(arm, cfg)
    start = arm.fk(q)[:3, 3]
    q, outs = run(arm, reg, q, lambda t: PALM0 + [0.0, -0.1, 0.0], 0.7, 3.0)
    assert outs[-1].joint_velocity.shape == (3,)
    np.testing.assert_allclose(arm.fk(q)[:3, 3] - start, [0.0, 0.0, 0.05], atol=1e-3)


def test_config_file_loads_and_bad_values_name_the_key():
    values, keep_out = split_keep_out(load_yaml_section(os.path.join(REPO, "config", "regulator.yaml"), "regulator"),
                                      "regulator")
    assert load_config(RegulatorConfig, values, section="regulator") == load_config(RegulatorConfig, {})
    assert keep_out == load_config(KeepOutConfig, {})
    with pytest.raises(ConfigError, match=r"regulator\.tool_speed_cap.*0\.25"):
        load_config(RegulatorConfig, {"tool_speed_cap": 0.4}, section="regulator")
    with pytest.raises(ConfigError, match="singular_band"):
        load_config(RegulatorConfig, {"singular_band": 0.0}, section="regulator")
