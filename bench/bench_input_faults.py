#!/usr/bin/env python3
"""Stops after input faults, in the unit tests' closed loop (tests/unit/test_control_regulator_faults.py: 30 Hz
camera, 20 ms latency, regulator at 100 Hz, perfect actuator) with the tool at its 0.15 m/s cap: for each fault
the time to rest [ms] and the tool's drift [mm] (median and max over where between two frames the fault starts),
the largest command acceleration [rad/s^2]; beside the old behaviour for a lost input (fixed 100 ms timeout, then
2 rad/s^2), measured in the same run.  Usage: python3 bench/bench_input_faults.py [PHASES]"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "unit"))
from test_control_regulator_faults import (CAMERA, CHAINS, FAULTS, LATENCY, MOVE_START, STROKE,  # noqa: E402
                                           Session, faulty)

from jaco_hand_teleop.config_loading import load_config  # noqa: E402
from jaco_hand_teleop.control.regulator_config import RegulatorConfig  # noqa: E402

OLD = {"hand_period_range": [0.0999, 0.1], "hand_gap_periods": 1.0, "hand_lost_periods": 1.0,
       "stop_deceleration": 2.0}   # the regulator before: 100 ms timeout, every stop at joint_acceleration_limit


def trial(chain, kind, phase, cfg):
    s = Session(chain, cfg)
    s.run(MOVE_START + 0.5)
    speed = s.tool_speed()
    t_kill = s.t + phase * CAMERA
    first_bad = int(np.ceil((t_kill - LATENCY) / CAMERA))
    s.run(s.t + 0.6, lambda k, obs: obs if k < first_bad else (None if kind == "lost" else faulty(kind, obs)))
    rest, drift = s.stop_after(t_kill if kind == "lost" else first_bad * CAMERA + LATENCY)
    return rest, drift, s.max_acceleration(), speed


def main(phases: int) -> int:
    assert MOVE_START + 0.5 < MOVE_START + STROKE   # the fault comes while the palm moves out
    new, old = load_config(RegulatorConfig, {}), load_config(RegulatorConfig, OLD)
    print(f"input faults at the 0.15 m/s tool speed cap, {phases} fault phases between two 30 Hz frames; "
          f"stop_deceleration {new.stop_deceleration:g} rad/s^2")
    for arm, chain in CHAINS.items():
        for kind in ["lost"] + FAULTS:
            for label, cfg in (("ours", new), ("old", old)) if kind == "lost" else (("ours", new),):
                runs = np.array([trial(chain, kind, p, cfg) for p in np.linspace(0.0, 0.99, phases)])
                rest, drift, accel, speed = runs.T
                print(f"{arm:17s} {kind:20s} {label:4s} rest median {1e3 * np.median(rest):4.0f} ms, max "
                      f"{1e3 * np.max(rest):4.0f} ms; drift median {1e3 * np.median(drift):5.1f} mm, max "
                      f"{1e3 * np.max(drift):5.1f} mm; max accel {np.max(accel):5.2f} rad/s^2; tool at the "
                      f"fault {np.min(speed):.3f}-{np.max(speed):.3f} m/s")
    return 0


if __name__ == "__main__":
    sys.exit(main(int(sys.argv[1]) if len(sys.argv) > 1 else 10))
