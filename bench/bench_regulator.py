#!/usr/bin/env python3
"""Regulator step time (median, p99) while tracking a moving hand, for the Jaco (6 DOF), the xArm6 (6 DOF) and the
KUKA iiwa (7 DOF, both from pybullet_data), beside a baseline measured in the same run: one FK plus one Jacobian
of the same chain (the kinematics every step needs at least, the floor); the CPU column is the thread's CPU time
(less sensitive to a busy machine than the wall clock). With --load the whole run is repeated
with a busy loop (a python3 process started here and ended by this script) competing for the CPU.
Usage: bench_regulator.py [steps=2000] [--load]"""
import os
import subprocess
import sys
import time

import numpy as np
import pybullet_data

from jaco_description.model_paths import BASE_LINK, TIP_LINK, urdf_path
from jaco_hand_teleop.camera.camera_mount import OPTICAL_IN_BODY, CameraMountConfig
from jaco_hand_teleop.config_loading import load_config
from jaco_hand_teleop.control.regulator import Regulator
from jaco_hand_teleop.control.regulator_config import RegulatorConfig
from jaco_hand_teleop.hand_observation import HandObservation
from jaco_hand_teleop.kinematic_chain import KinematicChain

ARMS = [("Jaco2 j2n6s300", urdf_path("j2n6s300"), BASE_LINK, TIP_LINK,
         np.array([4.8047, 2.9248, 1.0020, 4.2032, 1.4458, 1.3233])),
        ("KUKA iiwa (7 DOF)", os.path.join(pybullet_data.getDataPath(), "kuka_iiwa", "model.urdf"),
         "lbr_iiwa_link_0", "lbr_iiwa_link_7", np.array([0.0, 0.6, 0.0, -1.2, 0.0, 0.8, 0.0])),
        ("xArm6", os.path.join(pybullet_data.getDataPath(), "xarm", "xarm6_robot.urdf"), "link_base", "link6",
         np.array([0.0, -0.3, -0.8, 0.0, 1.0, 0.0]))]
DT = 0.01  # [s]


def stats(times):
    t = np.array(times) * 1e6
    return np.median(t), np.percentile(t, 99)


def main(argv) -> int:
    load = "--load" in argv
    argv = [a for a in argv if a != "--load"]
    steps = int(argv[0]) if argv else 2000
    run(steps, "idle")
    if load:
        busy = subprocess.Popen([sys.executable, "-c", "while True: pass"])
        try:
            run(steps, "under load (a busy loop on the other core)")
        finally:
            busy.kill()
            busy.wait()
    return 0


def run(steps: int, condition: str) -> None:
    print(f"--- {condition}")
    print(f"{'arm':20s} {'what':30s} {'median [us]':>12s} {'p99 [us]':>10s} {'CPU median [us]':>16s}")
    for name, path, base, tip, q0 in ARMS:
        chain = KinematicChain.from_urdf_file(path, base, tip)
        for mode in ("tracking", "joystick"):
            reg = Regulator(chain, load_config(RegulatorConfig, {"mode": mode}))
            reg.set_camera_pose(CameraMountConfig().body_pose() @ OPTICAL_IN_BODY)  # the default mount
            q, step_times, baseline, states, cpu_step, cpu_base = q0.copy(), [], [], set(), [], []
            for i in range(steps):
                t = i * DT
                ramp = min(max(t - 1.0, 0.0), 1.0)   # the hand starts moving smoothly after the engage dwell
                palm = np.array([0.0, 0.0, 0.8]) + 0.1 * ramp * np.array([np.sin(t), np.sin(0.7 * t),
                                                                          0.5 * np.sin(0.3 * t)])
                obs = HandObservation(stamp=t, present=True, position=palm, confidence=1.0, open_confidence=1.0)
                c0, t0 = time.thread_time(), time.perf_counter()
                chain.pose_and_jacobian(q)
                c1, t1 = time.thread_time(), time.perf_counter()
                out = reg.step(q, obs, t)
                c2, t2 = time.thread_time(), time.perf_counter()
                if t > 1.0:
                    baseline.append(t1 - t0)
                    step_times.append(t2 - t1)
                    cpu_base.append(c1 - c0)
                    cpu_step.append(c2 - c1)
                    states.add(out.state.label)
                q = q + out.joint_velocity * DT
            print(f"{name:20s} {'baseline: FK + Jacobian':30s} {stats(baseline)[0]:12.0f} {stats(baseline)[1]:10.0f} "
                  f"{stats(cpu_base)[0]:16.0f}")
            print(f"{name:20s} {'regulator step, ' + mode:30s} {stats(step_times)[0]:12.0f} "
                  f"{stats(step_times)[1]:10.0f} {stats(cpu_step)[0]:16.0f}   states: {', '.join(sorted(states))}",
                  flush=True)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
