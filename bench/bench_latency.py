#!/usr/bin/env python3
"""End-to-end latency of the teleoperation chain, unloaded and with one core kept busy, in one run (< 60 s).

Runs launch/teleop.launch camera:=synthetic_camera arm:=pybullet detector:=in_camera (the launch files and the
detector configuration `make demo` uses, on wall time and a roscore of its own): synthetic camera with the hand
detector in its process -> regulator -> hw_interface (PyBullet); `detector:=depth` measures the separate
hand_detector node instead. It watches the chain for PHASE seconds as it is, then for PHASE seconds while a load
generator (one `while True: pass` process) keeps one core busy, and prints per hop median and p99 [ms]:
  image -> camera_info received   (rendering and publishing: the camera stamps an image before rendering it)
  image -> /hand received         (camera + transport + detector)
  /hand -> command                (regulator: /hand received -> the first command computed from it received)
  image -> command                (the first /regulator/joint_command carrying an image stamp, received - stamp)
and the camera and /hand rates, each phase with the machine's load average. The last line is
`latency: loaded image->command median M ms p99 P ms; unloaded median M ms p99 P ms`.

Usage: source tools/env.sh && python3 bench/bench_latency.py [--phase SECONDS] [detector:=depth] [name:=value ...]"""
import argparse
import os
import socket
import subprocess
import sys
import threading
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STARTUP_TIMEOUT = 25.0   # [s] wall time for the chain's first stamped command
SETTLE = 2.0             # [s] after the chain is up / the load started, before measuring
LOAD = "while True: pass"


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("localhost", 0))
        return sock.getsockname()[1]


class Probe:
    """Receive times [s, wall] of the chain's topics, recorded from ``start`` on."""

    def __init__(self):
        import rospy
        from jaco_hand_teleop.msg import HandObservation
        from sensor_msgs.msg import CameraInfo, JointState
        self.lock = threading.Lock()
        self.recording = False
        self.clear()
        self.first_command = threading.Event()
        rospy.Subscriber("/camera/depth/camera_info", CameraInfo, self.on_info, queue_size=50, tcp_nodelay=True)
        rospy.Subscriber("/hand", HandObservation, self.on_hand, queue_size=50, tcp_nodelay=True)
        rospy.Subscriber("/regulator/joint_command", JointState, self.on_command, queue_size=50, tcp_nodelay=True)

    def clear(self) -> None:
        with self.lock:
            self.info, self.hand, self.command = [], {}, {}   # (stamp, received); stamp [ns] -> received [s]

    def on_info(self, msg) -> None:
        now = time.time()
        with self.lock:
            if self.recording:
                self.info.append((msg.header.stamp.to_sec(), now))

    def on_hand(self, msg) -> None:
        now = time.time()
        with self.lock:
            if self.recording:
                self.hand.setdefault(msg.header.stamp.to_nsec(), now)

    def on_command(self, msg) -> None:
        now = time.time()
        stamp = msg.header.stamp.to_nsec()
        if stamp:
            self.first_command.set()
        with self.lock:
            if self.recording and stamp:
                self.command.setdefault(stamp, now)

    def phase(self, seconds: float) -> dict:
        """Record for ``seconds`` and return the per-hop latencies [s], the rates [Hz] and the load average."""
        self.clear()
        with self.lock:
            self.recording = True
        time.sleep(seconds)
        with self.lock:
            self.recording = False
            info, hand, command = list(self.info), dict(self.hand), dict(self.command)
        stamps = sorted(command)
        return {
            "image -> camera_info received": [r - s for s, r in info],
            "image -> /hand received": [r - s * 1e-9 for s, r in hand.items()],
            "/hand -> command": [command[s] - hand[s] for s in stamps if s in hand],
            "image -> command": [command[s] - s * 1e-9 for s in stamps],
            "rates": {"camera": len(info) / seconds, "/hand": len(hand) / seconds},
            "load": os.getloadavg()[0],
        }


def stats(values) -> tuple:
    """(median, p99) [ms] of latencies [s]; nan when there are none."""
    if not values:
        return float("nan"), float("nan")
    ms = np.asarray(values) * 1e3
    return float(np.median(ms)), float(np.percentile(ms, 99))


def report(name: str, result: dict) -> None:
    rates = ", ".join(f"{topic} {hz:.1f} Hz" for topic, hz in result["rates"].items())
    print(f"{name} (load average {result['load']:.1f}; {rates}):")
    for hop, values in result.items():
        if isinstance(values, list):
            median, p99 = stats(values)
            print(f"  {hop:32s} median {median:6.1f} ms  p99 {p99:6.1f} ms  ({len(values)} samples)")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--phase", type=float, default=12.0, help="[s] length of each measured phase")
    parser.add_argument("launch_args", nargs="*", help="extra teleop.launch arguments (name:=value)")
    args = parser.parse_args()
    os.environ["ROS_MASTER_URI"] = f"http://localhost:{free_port()}"
    began = time.monotonic()
    detector = [] if any(a.startswith("detector:=") for a in args.launch_args) else ["detector:=in_camera"]
    command = ["roslaunch", "--no-summary", os.path.join(ROOT, "launch", "teleop.launch"),
               "camera:=synthetic_camera", "arm:=pybullet"] + detector + args.launch_args
    launch = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                              start_new_session=True)
    load = None
    try:
        import rospy
        rospy.init_node("bench_latency", anonymous=True, disable_signals=True)
        probe = Probe()
        if not probe.first_command.wait(STARTUP_TIMEOUT):
            print(f"bench_latency: no stamped command within {STARTUP_TIMEOUT:.0f} s of the launch", file=sys.stderr)
            return 1
        print(f"chain up after {time.monotonic() - began:.1f} s")
        time.sleep(SETTLE)
        unloaded = probe.phase(args.phase)
        load = subprocess.Popen([sys.executable, "-c", LOAD])
        time.sleep(SETTLE)
        loaded = probe.phase(args.phase)
    finally:
        if load is not None:
            load.kill()
            load.wait()
        os.killpg(launch.pid, 2)   # SIGINT to the launch's process group: roslaunch stops its nodes
        try:
            launch.wait(15.0)
        except subprocess.TimeoutExpired:
            os.killpg(launch.pid, 9)
            launch.wait()
    report("unloaded", unloaded)
    report("loaded (one core busy)", loaded)
    print(f"total {time.monotonic() - began:.1f} s")
    (lm, lp), (um, up) = stats(loaded["image -> command"]), stats(unloaded["image -> command"])
    print(f"latency: loaded image->command median {lm:.1f} ms p99 {lp:.1f} ms; unloaded median {um:.1f} ms "
          f"p99 {up:.1f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
