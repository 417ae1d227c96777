"""Benchmark of the hardware loop: the cost of one read -> safe command -> write cycle with the PyBullet Jaco
(beside the bare safety layer as a baseline), and the timing of the node's 100 Hz pacer running that cycle
(beside the pacer with an empty cycle, measured in the same run). Prints median and p99."""
import time

import numpy as np

from jaco_description.model_paths import urdf_path
from jaco_hand_teleop.config_loading import load_config
from jaco_hand_teleop.urdf_model import load_urdf_file
from jaco_hw_interface.hardware_loop import HardwareLoop
from jaco_hw_interface.jaco_defaults import JACO_ARM_JOINTS, JACO_FINGER_JOINTS, KINOVA_HOME
from jaco_hw_interface.loop_statistics import LoopStatistics
from jaco_hw_interface.pybullet_backend import PyBulletBackend, PyBulletConfig
from jaco_hw_interface.rate_pacer import RatePacer
from jaco_hw_interface.robot_hw import CommandMode, JointCommand
from jaco_hw_interface.robot_limits import RobotLimits

PERIOD = 0.01
CYCLES = 500


def _ms(values):
    values = np.asarray(values) * 1e3
    return f"median {np.median(values):7.3f} ms   p99 {np.percentile(values, 99):7.3f} ms"


def main():
    limits = RobotLimits.from_urdf(load_urdf_file(urdf_path()), JACO_ARM_JOINTS, JACO_FINGER_JOINTS)
    backend = PyBulletBackend(limits, open(urdf_path(), encoding="utf-8").read())
    backend.init(load_config(PyBulletConfig, {}), 0.0)
    loop = HardwareLoop(backend, 0.05, KINOVA_HOME, 0.3, 1.0)
    velocity = np.array([0.05, 0.02, -0.02, 0.05, 0.05, 0.05])

    safety_costs, cycle_costs = [], []
    request = JointCommand(CommandMode.VELOCITY, velocity, np.zeros(6), 0.0)
    for i in range(CYCLES):
        t = (i + 1) * PERIOD
        loop.watchdog.feed(t)
        start = time.perf_counter()
        loop.safety.apply(request, backend.state, t, PERIOD)
        safety_costs.append(time.perf_counter() - start)
    for i in range(CYCLES):
        t = (CYCLES + i + 1) * PERIOD
        loop.command_velocity(velocity if i % 100 < 50 else -velocity, t)
        start = time.perf_counter()
        loop.update(t, PERIOD)
        cycle_costs.append(time.perf_counter() - start)
    print(f"baseline  safety layer alone          {_ms(safety_costs)}")
    print(f"cycle     read+safety+write, PyBullet  {_ms(cycle_costs)}  (budget {PERIOD * 1e3:g} ms)")

    for name, work in (("baseline  pacer, empty cycle         ", lambda t: None),
                       ("paced     pacer, PyBullet cycle      ", lambda t: loop.update(t, PERIOD))):
        stats = LoopStatistics(PERIOD, window=CYCLES)
        pacer = RatePacer(PERIOD, time.monotonic, time.sleep)
        t0 = time.monotonic()
        for _ in range(CYCLES):
            wall = pacer.wait()
            stats.add(wall)
            loop.command_velocity(velocity, 100.0 + wall - t0)
            work(100.0 + wall - t0)
        s = stats.summary()
        print(f"{name} rate {s.rate:7.2f} Hz   jitter median {s.jitter_median * 1e3:6.3f} ms   "
              f"p99 {s.jitter_p99 * 1e3:6.3f} ms   overruns {pacer.overruns}")
    loop.shutdown(200.0)


if __name__ == "__main__":
    main()
