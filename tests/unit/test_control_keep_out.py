"""Cartesian keep-out zones on the executed command, in the regulator and in the hardware safety layer, on the
Jaco and on the Jaco with fast joints (3-10 rad/s): commands straight into the table, into the base cylinder and
out of the workspace box, integrated on an ideal arm. Reference: the zones' definition written out here and the
points' positions from their own KinematicChain (base -> that link), not the keep-out module's kinematics."""
import numpy as np
import pytest

from control_arms import JACO_HOME, fast_jaco_urdf
from jaco_description.model_paths import BASE_LINK, urdf_path
from jaco_hand_teleop.config_loading import load_config
from jaco_hand_teleop.control.keep_out import KeepOut
from jaco_hand_teleop.control.keep_out_config import KeepOutConfig
from jaco_hand_teleop.control.regulator_config import RegulatorConfig
from jaco_hand_teleop.errors import ConfigError
from jaco_hand_teleop.kinematic_chain import KinematicChain
from jaco_hand_teleop.urdf_model import parse_urdf
from jaco_hw_interface.arm_keep_out import arm_keep_out
from jaco_hw_interface.command_safety import CommandSafety
from jaco_hw_interface.command_watchdog import CommandWatchdog
from jaco_hw_interface.jaco_defaults import JACO_ARM_JOINTS, JACO_FINGER_JOINTS
from jaco_hw_interface.robot_hw import CommandMode, HardwareState, JointCommand
from jaco_hw_interface.robot_limits import RobotLimits
from test_control_regulator import PALM0, mounted_regulator, run

TOOL, WRIST = "j2n6s300_end_effector", "j2n6s300_link_5"
PERIOD = 0.01
ARMS = {"jaco": lambda: open(urdf_path("j2n6s300"), encoding="utf-8").read(), "jaco_fast_joints": fast_jaco_urdf}


def zone_of(p, cfg: KeepOutConfig) -> str:
    """The zone ``p`` [m] is in, straight from the configuration ("" = none)."""
    if p[2] < cfg.table_top + cfg.table_margin:
        return "table"
    if np.hypot(p[0], p[1]) < cfg.base_radius and p[2] < cfg.base_height:
        return "base"
    if np.any(p < np.array(cfg.box_min)) or np.any(p > np.array(cfg.box_max)):
        return "box"
    return ""


class Points:
    """The tool's and the wrist's positions [m] from chains of their own."""

    def __init__(self, urdf: str):
        model = parse_urdf(urdf)
        self.tool = KinematicChain(model, BASE_LINK, TOOL)
        self.wrist = KinematicChain(model, BASE_LINK, WRIST)

    def __call__(self, q):
        return self.tool.fk(q)[:3, 3], self.wrist.fk(q[:self.wrist.dof])[:3, 3]


# the base-frame direction of each push, and zones that make it reachable from home (tool at 0.21, -0.26, 0.51)
PUSHES = {
    "table": (np.array([0.0, 0.0, -1.0]), {}),
    "base": (np.array([-0.21, 0.26, -0.25]), {}),
    "box": (np.array([1.0, 0.0, 0.0]), {"box_max": (0.4, 0.95, 1.25)}),
}


def _optical(base_direction):
    """The palm offset [m, camera optical frame] that asks the default-mounted camera's joystick for a tool motion
    along ``base_direction`` (the camera faces the user, who faces the robot from +x)."""
    d = np.asarray(base_direction, float) / np.linalg.norm(base_direction)
    return 0.15 * np.array([-d[1], -d[2], d[0]])


def _joystick(chain, keep_out_values):
    cfg = load_config(KeepOutConfig, keep_out_values)
    reg = mounted_regulator(chain, load_config(RegulatorConfig, {"mode": "joystick"}))
    reg.keep_out = KeepOut.from_config(cfg, chain)
    q, _ = run(chain, reg, JACO_HOME.copy(), lambda t: PALM0, 0.0, 0.7)
    return reg, q, cfg


def _zones_met(points, qs, cfg):
    return [(i, zone_of(p, cfg)) for i, q in enumerate(qs) for p in points(q) if zone_of(p, cfg)]


@pytest.mark.parametrize("arm", sorted(ARMS))
@pytest.mark.parametrize("zone", sorted(PUSHES))
def test_regulator_keeps_the_tool_and_wrist_out_of_each_zone(arm, zone):
    urdf = ARMS[arm]()
    chain = KinematicChain.from_urdf_string(urdf, BASE_LINK, TOOL)
    points = Points(urdf)
    direction, values = PUSHES[zone]
    reg, q, cfg = _joystick(chain, values)
    qs, outs = [], []
    for t in np.arange(0.7, 8.0, PERIOD):   # 0.1 m/s for 7.3 s: past every zone
        q, step = run(chain, reg, q, lambda t: PALM0 + _optical(direction), t, t + PERIOD / 2)
        qs.append(q.copy())
        outs += step
    assert _zones_met(points, qs, cfg) == []
    messages = {o.message for o in outs}
    assert any(m.startswith(f"keep-out: {zone}") for m in messages), messages
    assert all(np.all(np.isfinite(o.joint_velocity)) for o in outs)
    distance = [min(np.hypot(*p[:2]) - cfg.base_radius if zone == "base" else np.inf,
                    p[2] - cfg.table_top - cfg.table_margin if zone == "table" else np.inf,
                    cfg.box_max[0] - p[0] if zone == "box" else np.inf) for p in (points(qs[-1])[0],)][0]
    assert distance < 0.01 or zone == "base"   # it went up to the zone (the base: the wrist may touch first)


@pytest.mark.parametrize("arm", sorted(ARMS))
def test_regulator_slides_along_the_table(arm):
    urdf = ARMS[arm]()
    chain = KinematicChain.from_urdf_string(urdf, BASE_LINK, TOOL)
    points = Points(urdf)
    reg, q, cfg = _joystick(chain, {})
    q, _ = run(chain, reg, q, lambda t: PALM0 + _optical([0.0, 0.0, -1.0]), 0.7, 8.0)
    floor = cfg.table_top + cfg.table_margin
    start = points(q)[0]
    assert start[2] - floor < 0.005                     # on the table
    qs = []
    for t in np.arange(8.0, 10.0, PERIOD):             # down and to the robot's left (+y), at 45 degrees
        q, _ = run(chain, reg, q, lambda t: PALM0 + _optical([0.0, 1.0, -1.0]), t, t + PERIOD / 2)
        qs.append(q.copy())
    assert _zones_met(points, qs, cfg) == []
    moved = points(q)[0] - start
    assert moved[1] > 0.5 * 0.1 / np.sqrt(2) * 2.0      # most of the sideways half of 0.1 m/s for 2 s


def test_regulator_lets_a_point_inside_a_zone_leave_only():
    urdf = ARMS["jaco"]()
    chain = KinematicChain.from_urdf_string(urdf, BASE_LINK, TOOL)
    points = Points(urdf)
    reg, q, cfg = _joystick(chain, {"table_top": 0.53})   # the tool (0.507 m) starts 4.3 cm under the "table"
    start = points(q)[0][2]
    heights = []
    for t in np.arange(0.7, 3.0, PERIOD):
        q, _ = run(chain, reg, q, lambda t: PALM0 + _optical([0.3, 0.0, -1.0]), t, t + PERIOD / 2)
        heights.append(points(q)[0][2])
    assert min(heights) >= start - 1e-6                  # pushed further in: it does not go deeper
    q, _ = run(chain, reg, q, lambda t: PALM0 + _optical([0.0, 0.0, 1.0]), 3.0, 5.0)
    assert points(q)[0][2] > 0.55 + 0.005                # pulled out: it leaves


def _safety(urdf, values):
    model = parse_urdf(urdf)
    limits = RobotLimits.from_urdf(model, JACO_ARM_JOINTS, JACO_FINGER_JOINTS)
    cfg = load_config(KeepOutConfig, dict(dict(deceleration=2.0, stop_distance=0.001), **values))
    watchdog = CommandWatchdog(0.05)
    return CommandSafety(limits, watchdog, 15.0, arm_keep_out(cfg, model, JACO_ARM_JOINTS)), watchdog, limits, cfg


def _state(q, v):
    s = HardwareState.zeros(6, 3)
    s.arm_position, s.arm_velocity = np.array(q, float), np.array(v, float)
    return s


@pytest.mark.parametrize("arm", sorted(ARMS))
@pytest.mark.parametrize("zone", sorted(PUSHES))
def test_safety_layer_keeps_the_points_out_of_each_zone_at_full_joint_speed(arm, zone):
    """A client that asks for the tool to go straight into the zone at 3 m/s (each joint within 1.5 x its limit,
    as the hardware loop lets through): the executed command keeps the tool and wrist out."""
    urdf = ARMS[arm]()
    safety, watchdog, limits, cfg = _safety(urdf, PUSHES[zone][1])
    points, direction = Points(urdf), PUSHES[zone][0] / np.linalg.norm(PUSHES[zone][0])
    q, v, qs, kept = JACO_HOME.copy(), np.zeros(6), [], set()
    for i in range(400):
        jac = points.tool.jacobian(q)[:3]
        want = np.linalg.pinv(jac) @ (3.0 * direction)
        want *= min(1.0, float(np.min(1.5 * limits.arm.velocity / np.maximum(np.abs(want), 1e-12))))
        watchdog.feed(i * PERIOD)
        cmd, report = safety.apply(JointCommand(CommandMode.VELOCITY, want, np.zeros(6), 0.0), _state(q, v),
                                   i * PERIOD, PERIOD)
        kept.add(report.keep_out.split(" ")[0])
        v = cmd.velocity
        q = q + v * PERIOD
        qs.append(q.copy())
    assert _zones_met(points, qs, cfg) == []
    assert zone in kept, kept


def test_safety_layer_slides_along_the_table_and_lets_a_point_out():
    urdf = ARMS["jaco"]()
    safety, watchdog, limits, cfg = _safety(urdf, {"table_top": 0.53})
    points = Points(urdf)
    q, v = JACO_HOME.copy(), np.zeros(6)

    def drive(direction, steps, t0):
        nonlocal q, v
        heights, ys = [], []
        for i in range(steps):
            want = np.linalg.pinv(points.tool.jacobian(q)[:3]) @ (0.1 * np.asarray(direction, float))
            t = t0 + i * PERIOD
            watchdog.feed(t)
            cmd, _ = safety.apply(JointCommand(CommandMode.VELOCITY, want, np.zeros(6), 0.0), _state(q, v), t,
                                  PERIOD)
            v = cmd.velocity
            q = q + v * PERIOD
            heights.append(points(q)[0][2])
            ys.append(points(q)[0][1])
        return np.array(heights), np.array(ys)

    start = points(q)[0]
    heights, ys = drive([0.0, 1.0, -1.0], 100, 0.0)      # inside (4.3 cm under the floor), down and sideways
    assert heights.min() >= start[2] - 1e-6 and ys[-1] - start[1] > 0.05
    heights, _ = drive([0.0, 0.0, 1.0], 150, 1.0)        # up: it leaves
    assert heights[-1] > 0.55 + 0.005


def test_points_off_the_chain_or_another_frame_are_one_line_config_errors():
    chain = KinematicChain.from_urdf_file(urdf_path("j2n6s300"), BASE_LINK, TOOL)
    with pytest.raises(ConfigError, match=r"keep_out\.points: link 'nowhere' is not on the chain.*link_5"):
        KeepOut.from_config(load_config(KeepOutConfig, {"points": [TOOL, "nowhere"]}), chain)
    with pytest.raises(ConfigError, match=r"keep_out\.base_link"):
        KeepOut.from_config(load_config(KeepOutConfig, {"base_link": "root"}), chain)
    with pytest.raises(ConfigError, match="box_min"):
        load_config(KeepOutConfig, {"box_min": [0.0, 0.0, 2.0]})
    assert KeepOut.from_config(load_config(KeepOutConfig, {"enabled": False}), chain) is None
