#!/usr/bin/env python3
"""Teleoperation sweep per arm: N random continuous reachable tool paths (jaco_hand_teleop.control.
path_following_trial: smooth joint-space walks inside the limits, tool <= 0.15 m/s, hand samples at 30 Hz,
regulator at 100 Hz, perfect actuators) on the arms of tests/unit/control_arms.py (the Jaco, the Jaco with
3-10 rad/s joints, KUKA iiwa, Franka Panda, Panda cut at panda_link5, xArm6, planar pendulum5). Prints per arm:
paths followed (tool within 5 mm / 0.05 rad of the path's end after 2 s), steps over the tool speed caps, over a
joint velocity limit, beyond a joint-limit margin, with NaN, the largest tool speed, end errors.
Usage: bench_regulator_paths.py [N=80] [arm ...]"""
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "unit"))
from control_arms import FAST_ARMS  # noqa: E402  (the arms the unit tests use)

from jaco_hand_teleop.control.path_following_trial import random_joint_walk, run_trial, trial_config  # noqa: E402


def main(argv) -> int:
    n = int(argv[0]) if argv else 80
    arms = argv[1:] or sorted(FAST_ARMS)
    print(f"{'arm':18s} {'followed':>14s} {'>v cap':>7s} {'>w cap':>7s} {'>qdot':>6s} {'>margin':>8s} {'NaN':>4s} "
          f"{'max v [m/s]':>11s} {'end err p50/max [mm]':>21s} {'time [s]':>8s}")
    for name in arms:
        chain = FAST_ARMS[name]()
        config = trial_config(chain)
        rng = np.random.default_rng(2024)
        t0 = time.perf_counter()
        results = [run_trial(chain, config, random_joint_walk(chain, rng)) for _ in range(n)]
        followed = sum(r.followed() for r in results)
        errors = np.array([r.end_position_error for r in results]) * 1e3
        print(f"{name:18s} {followed:5d}/{n:<3d} {100.0 * followed / n:4.0f}% "
              f"{sum(r.over_tool_speed for r in results):7d} {sum(r.over_tool_angular_speed for r in results):7d} "
              f"{sum(r.over_joint_speed for r in results):6d} {sum(r.limit_excursions for r in results):8d} "
              f"{sum(r.non_finite for r in results):4d} {max(r.max_tool_speed for r in results):11.4f} "
              f"{np.median(errors):10.1f}/{np.max(errors):<10.1f} {time.perf_counter() - t0:8.0f}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
