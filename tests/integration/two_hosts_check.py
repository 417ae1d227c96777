#!/usr/bin/env python3
"""rostest node (needs root): two hosts on one machine, as two network namespaces joined by a veth pair. The arm's
host runs the master, launch/arm_host.launch (PyBullet arm + regulator) and a probe; the camera's host runs
launch/camera_host.launch with the scripted hand. Cases:
- ROS_IP set on both sides: /hand crosses, the regulator tracks, the tool moves;
- the camera host's clock 150 ms ahead, then 150 ms behind (libfaketime): the same;
- no ROS_IP/ROS_HOSTNAME on the camera host (its hostname resolves to loopback): nothing crosses, and its nodes
  say why at start-up.
The rostest's own master (on the root namespace) is not used."""
import json
import os
import subprocess
import sys
import tempfile
import time
import unittest

import rospy
import rostest

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))
FAKETIME = "/usr/lib/x86_64-linux-gnu/faketime/libfaketime.so.1"
ARM_IP, CAMERA_IP = "10.231.7.2", "10.231.7.1"
PORT = 11411
LISTEN = 24.0          # [s] the probe listens this long: the scripted routine (~16 s, looping) twice over the
                       # engage, in case the camera host came up too late for the first (a busy machine)
SETTLE = 4.0           # [s] after the launches start, before the probe
WARNING = "other hosts cannot reach"


def sh(*command, check=True):
    return subprocess.run(list(command), check=check, capture_output=True, text=True)


class TwoHosts(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        tag = str(os.getpid() % 100000)
        cls.arm_ns, cls.camera_ns = f"jht{tag}a", f"jht{tag}c"
        cls.logs = tempfile.mkdtemp(prefix="jht_two_hosts.")
        for ns in (cls.arm_ns, cls.camera_ns):
            sh("ip", "netns", "add", ns)
            sh("ip", "-n", ns, "link", "set", "lo", "up")
        veth_a, veth_c = f"va{tag}", f"vc{tag}"
        sh("ip", "link", "add", veth_a, "type", "veth", "peer", "name", veth_c)
        sh("ip", "link", "set", veth_a, "netns", cls.arm_ns)
        sh("ip", "link", "set", veth_c, "netns", cls.camera_ns)
        sh("ip", "-n", cls.arm_ns, "addr", "add", f"{ARM_IP}/24", "dev", veth_a)
        sh("ip", "-n", cls.camera_ns, "addr", "add", f"{CAMERA_IP}/24", "dev", veth_c)
        sh("ip", "-n", cls.arm_ns, "link", "set", veth_a, "up")
        sh("ip", "-n", cls.camera_ns, "link", "set", veth_c, "up")
        cls.master = cls.spawn(cls.arm_ns, ["roscore", "-p", str(PORT)], "roscore", ros_ip=ARM_IP)
        time.sleep(3.0)
        cls.arm = cls.spawn(cls.arm_ns, ["roslaunch", "--wait", os.path.join(ROOT, "launch", "arm_host.launch"),
                                         "arm:=pybullet"], "arm_host", ros_ip=ARM_IP)
        time.sleep(6.0)

    @classmethod
    def tearDownClass(cls):
        for proc in (getattr(cls, "arm", None), getattr(cls, "master", None)):
            cls.stop(proc)
        for ns in (cls.arm_ns, cls.camera_ns):
            cls.kill_namespace(ns)
            sh("ip", "netns", "delete", ns, check=False)

    @classmethod
    def env(cls, ros_ip, extra=None):
        env = dict(os.environ, ROS_MASTER_URI=f"http://{ARM_IP}:{PORT}", ROS_LOG_DIR=cls.logs)
        env.pop("ROS_IP", None)
        env.pop("ROS_HOSTNAME", None)
        if ros_ip:
            env["ROS_IP"] = ros_ip
        env.update(extra or {})
        return env

    @classmethod
    def spawn(cls, ns, command, name, ros_ip, extra_env=None):
        log = open(os.path.join(cls.logs, f"{name}.log"), "w")
        return subprocess.Popen(["ip", "netns", "exec", ns] + command, env=cls.env(ros_ip, extra_env), stdout=log,
                                stderr=subprocess.STDOUT, start_new_session=True)

    @staticmethod
    def kill_namespace(ns):
        """Every process still running in the network namespace ``ns``."""
        pids = sh("ip", "netns", "pids", ns, check=False).stdout.split()
        if pids:
            subprocess.run(["kill", "-9"] + pids, check=False)

    @staticmethod
    def stop(proc):
        if proc is None or proc.poll() is not None:
            return
        os.killpg(proc.pid, 2)
        try:
            proc.wait(15.0)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, 9)
            proc.wait()

    def run_case(self, name, ros_ip, extra_env=None):
        """Start the camera host, probe from the arm host, stop the camera host; (probe result, camera host log)."""
        camera = self.spawn(self.camera_ns, ["roslaunch", os.path.join(ROOT, "launch", "camera_host.launch"),
                                             "source:=scripted_hand"], name, ros_ip, extra_env)
        try:
            time.sleep(SETTLE)
            probe = subprocess.run(["ip", "netns", "exec", self.arm_ns, sys.executable,
                                    os.path.join(ROOT, "tests", "integration", "two_hosts_probe.py"), str(LISTEN)],
                                   env=self.env(ARM_IP), capture_output=True, text=True, timeout=LISTEN + 30)
        finally:
            self.stop(camera)
            time.sleep(2.0)
            self.kill_namespace(self.camera_ns)   # the regulator sees the hand go, the arm stops before the next case
        with open(os.path.join(self.logs, f"{name}.log")) as stream:
            log = stream.read()
        lines = [line for line in probe.stdout.splitlines() if line.startswith("{")]
        self.assertTrue(lines, f"{name}: the probe printed nothing: {probe.stderr[-2000:]}")
        result = json.loads(lines[-1])
        rospy.loginfo("two hosts, %s: %s", name, result)
        return result, log

    def assert_tracked(self, name, result):
        self.assertGreater(result["hands"], 100, f"{name}: /hand did not cross the hosts: {result}")
        self.assertIn("tracking", result["states"], f"{name}: the regulator never tracked: {result}")
        self.assertGreater(result["tool_travel"], 0.05, f"{name}: the tool did not follow: {result}")

    def test_1_ros_ip_on_both_hosts(self):
        result, _ = self.run_case("ros_ip", CAMERA_IP)
        self.assert_tracked("ROS_IP set", result)

    def test_2_camera_clock_150ms_ahead(self):
        result, _ = self.run_case("clock_ahead", CAMERA_IP, dict(LD_PRELOAD=FAKETIME, FAKETIME="+0.15"))
        self.assert_tracked("camera clock +150 ms", result)

    def test_3_camera_clock_150ms_behind(self):
        result, _ = self.run_case("clock_behind", CAMERA_IP, dict(LD_PRELOAD=FAKETIME, FAKETIME="-0.15"))
        self.assert_tracked("camera clock -150 ms", result)

    def test_4_no_ros_ip_says_why(self):
        result, log = self.run_case("no_ros_ip", None)
        self.assertEqual(result["hands"], 0, f"/hand crossed without ROS_IP: {result}")
        self.assertNotIn("tracking", result["states"])
        self.assertIn(WARNING, log, "the camera host's nodes did not warn that they are unreachable")


if __name__ == "__main__":
    rospy.init_node("two_hosts_check")
    rostest.rosrun("jaco_hand_teleop", "two_hosts", TwoHosts, sys.argv)
