#!/usr/bin/env python3
"""A random soak in simulation, no ROS: the regulator (config/regulator.yaml, its keep-out zones included) and the
hardware loop (config/hw_interface.yaml: watchdog, limits, keep-out) around the PyBullet Jaco with its table and
cube, stepping together in simulated time (100 Hz; a 30 Hz camera, 20 ms latency). A scripted random hand engages,
moves (each engagement heads for the table, the base, the edge of the workspace or anywhere; the clutch ratchets the
tool on), leaves, and suffers random faults: frame gaps, NaN, absurd quaternions, palms far away or behind the
camera, jumps, and regulator stalls (no commands: the hardware watchdog stops the arm).

Counted on what the simulated arm did (its measured joints; the tool and wrist from chains of their own):
joint position limit violations, velocity over the URDF limit (x1.01), acceleration of the measured velocity over
hw_interface's limit (x1.25: the 240 Hz physics steps do not divide the 10 ms cycle), tool or wrist inside a
keep-out zone, non-finite commands sent by the regulator or the safety layer. All must be 0; exits 1 if not.
Usage: python3 bench/soak.py [MINUTES=10] [SEED=1]"""
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "unit"))
from test_control_keep_out import Points, zone_of  # noqa: E402
from test_control_regulator import PALM0, hand, mounted_regulator  # noqa: E402
from test_control_regulator_faults import CAMERA, FAULTS, LATENCY, faulty  # noqa: E402

from jaco_description.model_paths import BASE_LINK, TIP_LINK  # noqa: E402
from jaco_hand_teleop.config_loading import load_config, load_yaml_section  # noqa: E402
from jaco_hand_teleop.control.keep_out import KeepOut  # noqa: E402
from jaco_hand_teleop.control.keep_out_config import split_keep_out  # noqa: E402
from jaco_hand_teleop.control.regulator_config import RegulatorConfig  # noqa: E402
from jaco_hand_teleop.kinematic_chain import KinematicChain  # noqa: E402
from jaco_hand_teleop.urdf_model import parse_urdf  # noqa: E402
from jaco_hw_interface.arm_keep_out import arm_keep_out  # noqa: E402
from jaco_hw_interface.hardware_loop import HardwareLoop  # noqa: E402
from jaco_hw_interface.hw_interface_config import load_hw_interface_config  # noqa: E402
from jaco_hw_interface.robot_hw import CommandError  # noqa: E402
from jaco_hw_interface.robot_limits import RobotLimits  # noqa: E402
from jaco_description.model_paths import urdf_path  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
PERIOD = 0.01            # [s] regulator and hardware loop
SPEED_TOLERANCE = 1.01   # [-] measured speed / URDF limit
ACCELERATION_TOLERANCE = 1.25   # [-] measured acceleration / hw acceleration_limit (tests/unit/test_hw_extreme_...)
GOALS = {   # base-frame direction an engagement pushes the tool along
    "table": (0.0, 0.0, -1.0), "base": (-0.6, 0.6, -0.5), "out": (0.7, -0.7, 0.0), "up": (0.2, 0.0, 1.0)}


def optical(base_direction):
    """A camera optical-frame unit vector for a base-frame direction (the default mount faces the user)."""
    d = np.asarray(base_direction, float)
    d = d / np.linalg.norm(d)
    return np.array([-d[1], -d[2], d[0]])


class HandScript:
    """The random hand: segments (kind, start [s], end [s], data) generated as time goes on."""

    def __init__(self, rng):
        self.rng, self.segments, self.end = rng, [], 0.0
        self.counts = {}

    def _add(self, kind, duration, **data):
        self.segments.append((kind, self.end, self.end + duration, data))
        self.end += duration
        self.counts[kind] = self.counts.get(kind, 0) + 1

    def _engagement(self):
        rng = self.rng
        start = PALM0 + rng.uniform(-0.08, 0.08, 3)
        self._add("still", rng.uniform(0.7, 1.5), at=start)
        goal = list(GOALS.values())[rng.integers(len(GOALS))] if rng.random() < 0.8 else rng.normal(size=3)
        at = start
        for _ in range(rng.integers(1, 5)):
            step = optical(goal) * rng.uniform(0.05, 0.3) + rng.normal(0.0, 0.03, 3)
            target = start + np.clip(at + step - start, -0.3, 0.3)
            duration = max(float(np.linalg.norm(target - at)) / rng.uniform(0.1, 0.6), 0.2)
            self._add("move", duration, a=at, b=target)
            at = target
            roll = rng.random()
            if roll < 0.15:
                self._add("fault", rng.uniform(0.05, 0.6), at=at, fault=FAULTS[rng.integers(len(FAULTS))])
            elif roll < 0.25:
                self._add("gap", rng.uniform(0.03, 0.5), at=at)
            elif roll < 0.32:
                self._add("stall", rng.uniform(0.03, 0.6), at=at)
            self._add("still", rng.uniform(0.0, 1.0), at=at)
        self._add("absent", rng.uniform(0.2, 2.0))

    def at(self, t):
        while self.end <= t:
            self._engagement()
        while self.segments[0][2] <= t - 2.0:   # keep the last 2 s: frames arrive LATENCY late
            self.segments.pop(0)
        for kind, start, end, data in self.segments:
            if start <= t < end:
                return kind, start, end, data
        raise AssertionError(t)

    def observation(self, t):
        """The latest frame that has arrived by ``t`` (None before the first or during a gap)."""
        k = int(np.floor((t - LATENCY) / CAMERA + 1e-9))
        while k >= 0:
            stamp = k * CAMERA
            kind, start, end, data = self.at(stamp)
            if kind != "gap":
                break
            k -= 1
        if k < 0:
            return None
        if kind == "absent":
            return hand(stamp, PALM0, present=False, confidence=0.0, received=stamp + LATENCY)
        if kind == "move":
            s = (stamp - start) / (end - start)
            palm = data["a"] + (3 * s * s - 2 * s ** 3) * (data["b"] - data["a"])
        else:
            palm = data["at"]
        obs = hand(stamp, palm, received=stamp + LATENCY, orientation=np.array([0.0, 0.0, 0.0, 1.0]),
                   orientation_confidence=0.9)
        return faulty(data["fault"], obs) if kind == "fault" else obs


class Simulation:
    """The regulator and the hardware loop around the PyBullet Jaco with its table, configured from the YAMLs;
    :meth:`cycle` is one 10 ms step of both."""

    def __init__(self):
        reg_values, self.reg_zones = split_keep_out(load_yaml_section(os.path.join(REPO, "config", "regulator.yaml"),
                                                                      "regulator"), "regulator")
        hw_params = load_yaml_section(os.path.join(REPO, "config", "hw_interface.yaml"), "hw_interface")
        self.hw_cfg, backend_class, backend_cfg = load_hw_interface_config(hw_params, "hw_interface")
        hw_zones = split_keep_out(hw_params, "hw_interface")[1]
        with open(urdf_path("j2n6s300"), encoding="utf-8") as stream:
            urdf = stream.read()
        model = parse_urdf(urdf)
        cfg = self.hw_cfg
        self.limits = RobotLimits.from_urdf(model, cfg.arm_joints, cfg.finger_joints)
        self.backend = backend_class(self.limits, urdf)
        self.backend.init(backend_cfg, 0.0)
        self.loop = HardwareLoop(self.backend, cfg.watchdog_timeout, cfg.home, cfg.homing_speed_fraction,
                                 cfg.reconnect_interval, cfg.acceleration_limit, cfg.absurd_velocity_factor,
                                 arm_keep_out(hw_zones, model, cfg.arm_joints))
        self.chain = KinematicChain.from_urdf_string(urdf, BASE_LINK, TIP_LINK)
        self.reg = mounted_regulator(self.chain, load_config(RegulatorConfig, reg_values))
        self.reg.keep_out = KeepOut.from_config(self.reg_zones, self.chain)
        self.points = Points(urdf)

    def cycle(self, t, observation, stalled=False):
        """The regulator's step at ``t`` [s] (none when ``stalled``), its command into the loop, the loop's cycle:
        (regulator output or None, refused, loop result)."""
        out, refused, state = None, False, self.backend.state
        if not stalled:
            out = self.reg.step(state.arm_position.copy(), observation, t, state.arm_velocity.copy())
            try:
                self.loop.command_velocity(out.joint_velocity, t)
            except CommandError:
                refused = True
        return out, refused, self.loop.update(t, PERIOD)


def scene_contacts(backend) -> str:
    """The arm's links touching the table or the cube now, e.g. "j2n6s300_link_3-table" ("" = none)."""
    if backend.scene is None:
        return ""
    names = {backend.scene.table: "table", backend.scene.graspable: "cube"}
    touching = set()
    for contact in backend.client.getContactPoints(bodyA=backend.robot):
        if contact[2] in names:
            link = backend.client.getJointInfo(backend.robot, contact[3])[12].decode() if contact[3] >= 0 else "base"
            touching.add(f"{link}-{names[contact[2]]}")
    return ", ".join(sorted(touching))


def main(minutes: float, seed: int) -> int:
    sim, script = Simulation(), HandScript(np.random.default_rng(seed))
    reg_zones, hw_cfg, backend, points, arm = sim.reg_zones, sim.hw_cfg, sim.backend, sim.points, sim.limits.arm
    counts = dict(position=0, velocity=0, acceleration=0, keep_out=0, nan_regulator=0, nan_executed=0)
    seen = dict(states={}, keep_out_regulator=0, keep_out_hw=0, refused=0, tool_min_z=np.inf,
                tool_min_radius=np.inf, max_speed_ratio=0.0, max_acceleration=0.0)
    steps, previous, wall = int(round(minutes * 60.0 / PERIOD)), None, time.monotonic()
    for i in range(steps):
        t = round((i + 1) * PERIOD, 9)
        stalled = script.at(t)[0] == "stall"
        out, refused, result = sim.cycle(t, None if stalled else script.observation(t), stalled)
        seen["refused"] += refused
        if out is not None:
            seen["states"][out.state.label] = seen["states"].get(out.state.label, 0) + 1
            seen["keep_out_regulator"] += out.message.startswith("keep-out")
            counts["nan_regulator"] += not np.all(np.isfinite(out.joint_velocity))
        seen["keep_out_hw"] += bool(result.report.keep_out)
        counts["nan_executed"] += not np.all(np.isfinite(result.command.velocity))
        q, v = backend.state.arm_position, backend.state.arm_velocity
        counts["position"] += bool(np.any((q < arm.lower) | (q > arm.upper)))
        ratio = float(np.max(np.abs(v) / arm.velocity))
        seen["max_speed_ratio"] = max(seen["max_speed_ratio"], ratio)
        counts["velocity"] += ratio > SPEED_TOLERANCE
        if previous is not None:
            acceleration = float(np.max(np.abs(v - previous))) / PERIOD
            seen["max_acceleration"] = max(seen["max_acceleration"], acceleration)
            if acceleration > ACCELERATION_TOLERANCE * hw_cfg.acceleration_limit:
                counts["acceleration"] += 1
                contacts = scene_contacts(backend)
                print(f"acceleration {acceleration:.1f} rad/s^2 at {t:.2f} s, joint "
                      f"{int(np.argmax(np.abs(v - previous)))}, hand {script.at(t)[0]}, {result.report}, "
                      f"executed {np.round(result.command.velocity, 3).tolist()} {contacts}", flush=True)
        previous = v.copy()
        tool, wrist = points(q)
        counts["keep_out"] += bool(zone_of(tool, reg_zones) or zone_of(wrist, reg_zones))
        seen["tool_min_z"] = min(seen["tool_min_z"], float(tool[2]), float(wrist[2]))
        seen["tool_min_radius"] = min(seen["tool_min_radius"], float(np.hypot(*tool[:2])),
                                      float(np.hypot(*wrist[:2])))
    elapsed = time.monotonic() - wall
    print(f"soak: {minutes:g} simulated min ({steps} cycles) in {elapsed:.0f} s wall, seed {seed}")
    print("hand segments: " + ", ".join(f"{k} {n}" for k, n in sorted(script.counts.items())))
    print("regulator states [cycles]: " + ", ".join(f"{k} {n}" for k, n in sorted(seen["states"].items())))
    print(f"keep-out acting: regulator {seen['keep_out_regulator']} cycles, hw {seen['keep_out_hw']} cycles; "
          f"lowest tool/wrist z {seen['tool_min_z']:.4f} m (floor {reg_zones.table_top + reg_zones.table_margin:g}),"
          f" nearest the base axis {seen['tool_min_radius']:.4f} m; refused commands {seen['refused']}")
    print(f"max measured speed / limit {seen['max_speed_ratio']:.3f}, max measured acceleration "
          f"{seen['max_acceleration']:.2f} rad/s^2 (limit {hw_cfg.acceleration_limit:g})")
    print("violations: " + ", ".join(f"{k} {n}" for k, n in counts.items()))
    return 0 if not any(counts.values()) else 1


if __name__ == "__main__":
    sys.exit(main(float(sys.argv[1]) if len(sys.argv) > 1 else 10.0, int(sys.argv[2]) if len(sys.argv) > 2 else 1))
