#!/usr/bin/env python3
"""The fault suite's summary (issue 14): one table, for each fault the time to rest [ms], the tool's drift [mm],
limit violations, NaN published and whether the system resumed, measured on the pure cores (fast, no ROS):

- hand input lost / absurd (each kind): the regulator in the unit tests' closed loop (tests/unit/
  test_control_regulator_faults.py: 30 Hz camera, 20 ms latency, perfect actuator), the fault while the tool moves
  at its 0.15 m/s cap, over 5 phases between two frames; then the hand holds still: resumed = tracking again.
  Violations: commands over a joint's velocity limit, or changing faster than stop_deceleration, or joints leaving
  their URDF range.
- regulator killed / stopped (SIGSTOP) = its commands stop: the hardware loop around the PyBullet Jaco
  (tests/unit/test_hw_extreme_commands.py's arm) at half speed; resumed = fresh commands move it again.
- extreme commands (1e9 rad/s, reversals at 1.49 x the limits, a trajectory 100 rad away): the same arm, measured.
- keep-out pushes: the regulator (joystick) and the safety layer (a client asking 3 m/s) driving the tool into the
  table, the base and out of the box (tests/unit/test_control_keep_out.py); drift = closest approach [mm, > 0 =
  outside]; resumed = it moves away again when asked.
The node-level counterparts are rostests, cited in the last column. Usage: python3 bench/bench_faults.py"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "unit"))
import test_control_keep_out as keep_out_tests  # noqa: E402
import test_hw_extreme_commands as extreme  # noqa: E402
from control_arms import JACO_HOME  # noqa: E402
from test_control_regulator import hand  # noqa: E402
from test_control_regulator_faults import (CAMERA, CHAINS, FAULTS, LATENCY, MOVE_START, DT, Session,  # noqa: E402
                                           faulty)
from jaco_hand_teleop.control.teleop_status import TeleopState  # noqa: E402

PHASES = np.linspace(0.0, 0.99, 5)
TABLE = ["| case | rest [ms] | drift [mm] | violations | NaN | resumed | node-level rostest |", "|---|---|---|---|---|---|---|"]
ROSTESTS = {"lost": "regulator_follows_hand (source killed)", "nan": "regulator_stall_and_nan",
            "killed": "hw_watchdog", "sigstop": "regulator_stall_and_nan", "extreme": "hw_extreme_commands",
            "kinova": "hw_kinova_link_fault, hw_kinova_sigint_*", "clock": "two_hosts"}


def row(case, rest, drift, violations, nan, resumed, where):
    """One line of the table, kept for the end (PyBullet's warnings go to stdout meanwhile)."""
    rest_text = "-" if rest is None else f"{1e3 * min(rest):4.0f}-{1e3 * max(rest):4.0f}"
    drift_text = f"{1e3 * min(drift):5.1f}-{1e3 * max(drift):5.1f}"
    TABLE.append(f"| {case:38s} | {rest_text:>9s} | {drift_text:>11s} | {violations:10d} | {nan:3d} | {resumed:7s} | "
                 f"{where} |")


def input_fault(chain, kind, phase):
    """(rest [s], drift [m], violations, NaN commands, resumed) of one input fault in the closed loop."""
    s = Session(chain)
    s.run(MOVE_START + 0.5)
    t_fault = s.t + phase * CAMERA
    first_bad = int(np.ceil((t_fault - LATENCY) / CAMERA))
    s.run(s.t + 0.6, lambda k, obs: obs if k < first_bad else (None if kind == "lost" else faulty(kind, obs)))
    rest, drift = s.stop_after(t_fault if kind == "lost" else first_bad * CAMERA + LATENCY)
    after = len(s.log)
    still = s.camera(s.t, lambda k, obs: obs).position   # the palm from now on, held still
    s.run(s.t + 2.5, lambda k, obs: hand(obs.stamp, still, received=obs.received))
    commands = np.array([e[1] for e in s.log])
    q = JACO_HOME + np.cumsum(commands, axis=0) * DT
    cfg = s.reg.config
    violations = int(np.sum(np.any(np.abs(commands) > chain.velocity_limits * (1 + 1e-9), axis=1))
                     + np.sum(np.any(np.abs(np.diff(commands, axis=0)) > cfg.stop_deceleration * DT * (1 + 1e-6),
                                     axis=1))
                     + np.sum(np.any((q < chain.lower) | (q > chain.upper), axis=1)))
    nan = int(np.sum(~np.all(np.isfinite(commands), axis=1)))
    resumed = any(e[2] == TeleopState.TRACKING for e in s.log[after:])
    return rest, drift, violations, nan, resumed


def hardware_run(command, seconds, fast=False, table=False):
    loop, backend, limits = extreme._arm(fast, table=table)
    stamps, positions, velocities, refused = extreme._drive(loop, backend, command, seconds)
    reported, differenced = extreme._speed_ratio(limits, stamps, positions, velocities)
    violations = int(np.sum(np.abs(velocities) > limits.velocity * extreme.SPEED_TOLERANCE)
                     + np.sum((positions < limits.lower) | (positions > limits.upper)))
    if not table:
        accelerations = np.abs(np.diff(np.diff(positions, axis=0) / np.diff(stamps)[:, None], axis=0))
        violations += int(np.sum(accelerations > extreme.ACCELERATION * extreme.ACCELERATION_TOLERANCE))
    nan = int(np.sum(~np.isfinite(positions)))
    return stamps, positions, velocities, refused, violations, nan, limits


def commands_stop(fast, absurd):
    """The hardware loop moving the tool at 0.15 m/s until 0.5 s; then no commands (regulator killed or stopped)
    or 1e9 rad/s ones (refused); fresh commands again after 1.5 s: (rest [s], drift [m], violations, NaN,
    resumed)."""
    tool = keep_out_tests.Points(extreme._jaco_urdf(fast)).tool
    direction = np.array([1, -1, 1, 1, -1, 1], float)
    cruise = direction * 0.15 / np.linalg.norm(tool.jacobian(JACO_HOME)[:3] @ direction)

    def command(t):
        if t <= 0.5 or t > 1.5:
            return cruise
        return 1e9 * (1 if int(round(t / 0.01)) % 2 else -1) * np.ones(6) if absurd else None
    stamps, positions, velocities, _, violations, nan, _ = hardware_run(command, 2.0, fast)
    moving = np.max(np.abs(velocities), axis=1) > 1e-3
    rest_index = next(i for i in range(len(stamps)) if stamps[i] > 0.5 and not moving[i])
    last = int(np.searchsorted(stamps, 0.5))
    drift = np.linalg.norm(tool.fk(positions[rest_index])[:3, 3] - tool.fk(positions[last])[:3, 3])
    return [stamps[rest_index] - 0.5], [drift], violations, nan, bool(np.any(moving[stamps > 1.6]))


def reversals(fast):
    """Full-speed reversals every cycle at 1.49 x the limits (accepted, scaled), then a normal command."""
    top = 1.49 * extreme._arm(fast, table=False)[2].velocity

    def command(t):
        return top * (1 if int(round(t / 0.01)) % 2 else -1) if t <= 1.5 else top / 3.0
    stamps, positions, velocities, refused, violations, nan, _ = hardware_run(command, 2.0, fast)
    return violations, nan, bool(np.any(np.max(np.abs(velocities), axis=1)[stamps > 1.6] > 1e-3))


def closest(points, qs, zones, zone):
    """[m] the closest approach of the tool or wrist to ``zone`` (> 0 = outside) over the joint positions ``qs``."""
    return min(d for q in qs for p in points(q) for name, d, _ in zones.boundaries(p) if name == zone)


def keep_out_regulator(arm, zone):
    """The regulator's joystick pushes the tool into ``zone`` for 7.3 s, then away for 2 s."""
    urdf = keep_out_tests.ARMS[arm]()
    chain = keep_out_tests.KinematicChain.from_urdf_string(urdf, keep_out_tests.BASE_LINK, keep_out_tests.TOOL)
    points = keep_out_tests.Points(urdf)
    direction, values = keep_out_tests.PUSHES[zone]
    reg, q, cfg = keep_out_tests._joystick(chain, values)
    qs, outs = [], []
    for sign, t0, t1 in ((1.0, 0.7, 8.0), (-1.0, 8.0, 10.0)):
        palm = keep_out_tests.PALM0 + sign * keep_out_tests._optical(direction)
        for t in np.arange(t0, t1, keep_out_tests.PERIOD):
            q, step = keep_out_tests.run(chain, reg, q, lambda t: palm, t, t + keep_out_tests.PERIOD / 2)
            qs.append(q.copy())
            outs += step
        if sign > 0:
            pushed = points(q)[0]
    inside = len(keep_out_tests._zones_met(points, qs, cfg))
    nan = sum(not np.all(np.isfinite(o.joint_velocity)) for o in outs)
    return closest(points, qs, reg.keep_out.zones, zone), inside, nan, np.linalg.norm(points(q)[0] - pushed) > 0.01


def keep_out_hardware(arm, zone):
    """A client asks the safety layer for 3 m/s of the tool into ``zone`` for 4 s, then away for 1 s."""
    urdf = keep_out_tests.ARMS[arm]()
    safety, watchdog, limits, cfg = keep_out_tests._safety(urdf, keep_out_tests.PUSHES[zone][1])
    points = keep_out_tests.Points(urdf)
    direction = keep_out_tests.PUSHES[zone][0] / np.linalg.norm(keep_out_tests.PUSHES[zone][0])
    q, v, qs, nan = JACO_HOME.copy(), np.zeros(6), [], 0
    for i in range(500):
        want = np.linalg.pinv(points.tool.jacobian(q)[:3]) @ (3.0 * direction * (1 if i < 400 else -1))
        want *= min(1.0, float(np.min(1.5 * limits.arm.velocity / np.maximum(np.abs(want), 1e-12))))
        watchdog.feed(i * 0.01)
        cmd, _ = safety.apply(keep_out_tests.JointCommand(keep_out_tests.CommandMode.VELOCITY, want, np.zeros(6),
                                                          0.0), keep_out_tests._state(q, v), i * 0.01, 0.01)
        v = cmd.velocity
        nan += not np.all(np.isfinite(v))
        q = q + v * 0.01
        qs.append(q.copy())
        if i == 399:
            pushed = points(q)[0]
    inside = len(keep_out_tests._zones_met(points, qs, cfg))
    return closest(points, qs, safety.keep_out.zones, zone), inside, nan, np.linalg.norm(points(q)[0] - pushed) > 0.01


def main() -> int:
    for arm, chain in CHAINS.items():
        for kind in ["lost"] + FAULTS:
            runs = [input_fault(chain, kind, p) for p in PHASES]
            rest, drift, violations, nan, resumed = zip(*runs)
            row(f"{arm}: hand {kind}", rest, drift, sum(violations), sum(nan), "yes" if all(resumed) else "NO",
                ROSTESTS.get(kind, "regulator_follows_hand / unit tests"))
    for fast in (False, True):
        arm = "jaco_fast_joints" if fast else "jaco"
        for absurd, case, where in ((False, "commands stop (killed, SIGSTOP)", "hw_watchdog, regulator_stall_and_nan"),
                                    (True, "1e9 rad/s commands (refused)", "hw_extreme_commands")):
            rest, drift, violations, nan, resumed = commands_stop(fast, absurd)
            row(f"{arm}: {case}", rest, drift, violations, nan, "yes" if resumed else "NO", where)
        violations, nan, resumed = reversals(fast)
        row(f"{arm}: reversals each cycle at 1.49 x limit", None, [0.0], violations, nan,
            "yes" if resumed else "NO", "hw_extreme_commands")
    for arm in sorted(keep_out_tests.ARMS):
        for zone in sorted(keep_out_tests.PUSHES):
            for layer, push in (("regulator", keep_out_regulator), ("hw safety layer", keep_out_hardware)):
                distance, inside, nan, resumed = push(arm, zone)
                row(f"{arm}: {layer} pushed into {zone}", None, [distance], inside, nan,
                    "yes" if resumed else "NO", "none (pure core only)")
    print("\n" + "\n".join(TABLE))
    print("keep-out rows: drift = the closest approach of the tool or wrist to the zone [mm, > 0 = outside], "
          "violations = samples of either inside it")
    return 0


if __name__ == "__main__":
    sys.exit(main())
