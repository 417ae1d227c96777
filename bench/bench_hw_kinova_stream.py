"""Benchmark of the Kinova stream against the fake SDK (tests/unit/fake_kinova_sdk, built here with gcc): the
intervals between the points the SDK received while the loop ran at 100 Hz with the node's pacer, the deepest
the arm's FIFO got, and the cost of one read+write cycle through ctypes beside a bare ctypes call (baseline)."""
import ctypes
import os
import subprocess
import tempfile
import time

import numpy as np

from jaco_description.model_paths import urdf_path
from jaco_hand_teleop.config_loading import load_config
from jaco_hand_teleop.urdf_model import load_urdf_file
from jaco_hw_interface import kinova_sdk
from jaco_hw_interface.hardware_loop import HardwareLoop
from jaco_hw_interface.jaco_defaults import JACO_ARM_JOINTS, JACO_FINGER_JOINTS, KINOVA_HOME
from jaco_hw_interface.kinova_backend import KinovaBackend, KinovaConfig
from jaco_hw_interface.rate_pacer import RatePacer
from jaco_hw_interface.robot_limits import RobotLimits

SOURCE = os.path.join(os.path.dirname(__file__), "..", "tests", "unit", "fake_kinova_sdk", "fake_kinova_sdk.c")
PERIOD, SECONDS = 0.01, 3.0


def main():
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "USBCommandLayerUbuntu.so")
        subprocess.run(["gcc", "-O2", "-shared", "-fPIC", "-o", path, SOURCE, "-lm"], check=True)
        fake = ctypes.CDLL(path)
        fake.FakeKinova_Record.argtypes = [ctypes.c_int, ctypes.POINTER(kinova_sdk.TrajectoryPoint),
                                           ctypes.POINTER(ctypes.c_double)]
        limits = RobotLimits.from_urdf(load_urdf_file(urdf_path()), JACO_ARM_JOINTS, JACO_FINGER_JOINTS)
        backend = KinovaBackend(limits, "")
        backend.init(load_config(KinovaConfig, dict(sdk_path=path, check_usb=False)), 0.0)
        loop = HardwareLoop(backend, 0.05, KINOVA_HOME, 0.3, 1.0)

        baseline, cycle = [], []
        for i in range(500):
            start = time.perf_counter()
            fake.FakeKinova_MaxFifo()
            baseline.append(time.perf_counter() - start)
        pacer = RatePacer(PERIOD, time.monotonic, time.sleep)
        t0 = time.monotonic()
        while time.monotonic() - t0 < SECONDS:
            t = pacer.wait() - t0
            loop.command_velocity([0.05, 0, 0, 0, 0, 0.05], t)
            start = time.perf_counter()
            loop.update(t, PERIOD)
            cycle.append(time.perf_counter() - start)
        stamps = []
        for i in range(fake.FakeKinova_RecordCount()):
            point, stamp = kinova_sdk.TrajectoryPoint(), ctypes.c_double()
            fake.FakeKinova_Record(i, ctypes.byref(point), ctypes.byref(stamp))
            stamps.append(stamp.value)
        loop.shutdown(SECONDS)
    intervals = np.diff(stamps) * 1e3
    print(f"points received {len(stamps)} in {SECONDS:g} s: rate {len(intervals) / (stamps[-1] - stamps[0]):.2f} Hz")
    print(f"interval between points  median {np.median(intervals):.3f} ms  p99 {np.percentile(intervals, 99):.3f} ms  "
          f"max {np.max(intervals):.3f} ms")
    print(f"deepest FIFO {fake.FakeKinova_MaxFifo()} points (2000 = full)")
    print(f"baseline  one bare ctypes call   median {np.median(baseline) * 1e6:7.1f} us  "
          f"p99 {np.percentile(baseline, 99) * 1e6:7.1f} us")
    print(f"cycle     read (3 SDK calls) + safety + write  median {np.median(cycle) * 1e6:7.1f} us  "
          f"p99 {np.percentile(cycle, 99) * 1e6:7.1f} us")


if __name__ == "__main__":
    main()
