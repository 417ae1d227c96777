#!/usr/bin/env python3
"""rostest node for hw_kinova_link_fault.test, hw_kinova_sigint_in_fault.test and hw_kinova_sigint_at_start.test:
the hw_interface node on the fake Kinova SDK (the wrapper hw_kinova_fake_sdk.py leaves the fake's call/point log,
the node's stderr and its exit status beside ~sdk_log). Phases, each measured and printed:
- link fault: SIGUSR1 unplugs the fake's USB cable while joint 1 streams: /joint_states must stop within
  STATE_STOP_BOUND and stay silent; SIGUSR2 plugs it back: they must resume within the reconnect interval plus a
  margin, at the position they stopped at; after /hw_interface/resume joint 1 follows commands again
  (~scenario "stream_then_sigint" only);
- SIGINT while streaming (or with the cable out: ~scenario "sigint_in_fault", or during a start that finds no arm:
  "sigint_during_start"): the fake must receive an all-zero point within ZERO_POINT_BOUND of the signal (when the
  link is up), then the close sequence; the node exits with 0 and no traceback."""
import os
import signal
import sys
import threading
import time
import unittest
import xmlrpc.client

import numpy as np
import rosgraph
import rospy
import rostest
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray
from std_srvs.srv import Trigger

JOINT = "j2n6s300_joint_1"
SPEED = 0.2  # [rad/s] commanded on joint 1
PERIOD = 0.01  # [s] the Kinova loop
STATE_STOP_BOUND = 0.03  # [s] last /joint_states after the unplug: the next cycle fails, + transport
ZERO_POINT_BOUND = 0.02  # [s] from SIGINT to the zero point at the SDK
RESUME_MARGIN = 0.3  # [s] beyond the reconnect interval for the first /joint_states after the replug
SILENT = 1.5  # [s] the cable stays out this long


def read_sdk_log(path):
    """(calls, points): [(t [s] CLOCK_MONOTONIC, name)], [(t, actuators[7] [deg/s], fingers[3])] from the fake."""
    calls, points = [], []
    with open(path, encoding="utf-8") as log:
        for line in log:
            fields = line.split()
            if fields[0] == "call":
                calls.append((float(fields[1]), fields[2]))
            elif fields[0] == "point":
                values = [float(v) for v in fields[4:]]
                points.append((float(fields[1]), values[:7], values[7:]))
    return calls, points


class HwKinovaFaults(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.states = []  # (arrival [s] wall, stamp [s], position [rad], velocity [rad/s]) of joint 1
        self.command = [0.0] * 6
        self.streaming = True
        self.log = rospy.get_param("~sdk_log")
        self.scenario = rospy.get_param("~scenario")
        self.reconnect_interval = rospy.get_param("/hw_interface/reconnect_interval")
        rospy.Subscriber("/joint_states", JointState, self.on_state, queue_size=200, tcp_nodelay=True)
        self.pub = rospy.Publisher("/joint_group_velocity_controller/command", Float64MultiArray, queue_size=1)
        deadline = time.time() + 30.0
        if self.scenario == "sigint_during_start":  # it never streams: wait for it to register
            self.pid = self._wait_for_pid(deadline)
            return
        while not self.states and time.time() < deadline and not rospy.is_shutdown():
            time.sleep(0.05)
        self.assertTrue(self.states, "no /joint_states within 30 s")
        while self.pub.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.05)
        self.pid = self._wait_for_pid(deadline)
        threading.Thread(target=self._stream, daemon=True).start()

    def _wait_for_pid(self, deadline):
        master = rosgraph.Master(rospy.get_name())
        while time.time() < deadline:
            try:
                uri = master.lookupNode("/hw_interface")
                return xmlrpc.client.ServerProxy(uri).getPid(rospy.get_name())[2]
            except rosgraph.MasterError:
                time.sleep(0.05)
        self.fail("hw_interface did not register within 30 s")

    def tearDown(self):
        self.streaming = False

    def on_state(self, msg):
        i = msg.name.index(JOINT)
        with self.lock:
            self.states.append((time.time(), msg.header.stamp.to_sec(), msg.position[i], msg.velocity[i]))

    def _stream(self):
        """Publish ``self.command`` at 100 Hz while ``self.streaming``."""
        while self.streaming and not rospy.is_shutdown():
            self.pub.publish(Float64MultiArray(data=list(self.command)))
            time.sleep(PERIOD)

    def _states(self, start, end=float("inf")):
        with self.lock:
            return [s for s in self.states if start <= s[0] <= end]

    def _unplug(self):
        """Pull the cable while joint 1 moves; returns the wall time [s] of the signal."""
        self.command = [SPEED, 0, 0, 0, 0, 0]
        time.sleep(0.5)
        unplugged = time.time()
        os.kill(self.pid, signal.SIGUSR1)
        time.sleep(SILENT)
        before = self._states(unplugged - 0.2, unplugged)
        after = self._states(unplugged)
        self.assertTrue(before, "no /joint_states just before the unplug")
        last = after[-1][0] - unplugged if after else 0.0
        print(f"[hw_kinova_faults] unplugged: last /joint_states {last * 1e3:.1f} ms after the signal "
              f"({len(after)} after it), then none for {SILENT - last:.2f} s")
        self.assertLessEqual(last, STATE_STOP_BOUND, "/joint_states kept coming after the link fault")
        return unplugged

    def _sigint(self, link_up: bool):
        sent = time.monotonic()
        os.kill(self.pid, signal.SIGINT)
        deadline = time.time() + 20.0
        while not os.path.exists(self.log + ".exit") and time.time() < deadline:
            time.sleep(0.05)
        self.assertTrue(os.path.exists(self.log + ".exit"), "hw_interface did not exit within 20 s of SIGINT")
        with open(self.log + ".exit", encoding="utf-8") as status:
            exit_status = int(status.read())
        with open(self.log + ".stderr", encoding="utf-8", errors="replace") as stderr:
            errors = stderr.read()
        calls, points = read_sdk_log(self.log)
        closing = [name for t, name in calls if t > sent]
        print(f"[hw_kinova_faults] SIGINT ({self.scenario}): exit status {exit_status}, "
              f"SDK calls after it {closing}")
        self.assertEqual(exit_status, 0)
        self.assertNotIn("Traceback", errors)
        self.assertEqual(closing[-1], "CloseAPI")
        if not link_up:
            return
        later = [(t - sent, a) for t, a, _ in points if t > sent]
        zeros = [dt for dt, a in later if not any(a)]
        self.assertTrue(zeros, "no zero point after SIGINT")
        moving_after_zero = [dt for dt, a in later if any(a) and dt > zeros[0]]
        print(f"[hw_kinova_faults] SIGINT: zero point {zeros[0] * 1e3:.1f} ms after the signal; "
              f"{len(later)} point(s) after the signal, {len(moving_after_zero)} moving after the zero")
        self.assertLessEqual(zeros[0], ZERO_POINT_BOUND)
        self.assertFalse(moving_after_zero)
        self.assertGreater(later[0][0], 0.0)

    def test_link_fault_and_sigint(self):
        if self.scenario == "sigint_during_start":
            time.sleep(1.0)  # inside the paced retries of a start that finds no arm
            self._sigint(link_up=False)
            self.assertFalse(read_sdk_log(self.log)[1], "points were sent")
            return
        unplugged = self._unplug()
        if self.scenario == "sigint_in_fault":
            self._sigint(link_up=False)
            return
        q_stop = self._states(unplugged - 0.2, unplugged + STATE_STOP_BOUND)[-1][2]
        plugged = time.time()
        os.kill(self.pid, signal.SIGUSR2)
        deadline = plugged + self.reconnect_interval + 5.0
        while not self._states(plugged) and time.time() < deadline:
            time.sleep(0.01)
        resumed = self._states(plugged)
        self.assertTrue(resumed, "/joint_states did not resume after the replug")
        delay = resumed[0][0] - plugged
        print(f"[hw_kinova_faults] replugged: /joint_states again {delay * 1e3:.0f} ms after the signal "
              f"(reconnect interval {self.reconnect_interval:g} s); joint 1 moved {abs(resumed[0][2] - q_stop):.5f} "
              "rad while the link was down")
        self.assertLessEqual(delay, self.reconnect_interval + RESUME_MARGIN)
        self.assertLess(abs(resumed[0][2] - q_stop), SPEED * 2 * PERIOD)  # at most the points queued at the fault
        self.assertTrue(rospy.ServiceProxy("/hw_interface/resume", Trigger)().success)
        begin = time.time()
        time.sleep(0.8)
        t, _, q, v = (np.array(c) for c in zip(*self._states(begin + 0.3)))
        slope = np.polyfit(t, q, 1)[0]  # finite-difference reference of the published positions
        print(f"[hw_kinova_faults] after resume: joint 1 at {slope:.3f} rad/s by finite differences, "
              f"{np.median(v):.3f} rad/s reported (commanded {SPEED})")
        self.assertAlmostEqual(slope, SPEED, delta=0.02)
        self.assertAlmostEqual(float(np.median(v)), SPEED, delta=0.02)  # the velocity readout at the true scale
        self._sigint(link_up=True)


if __name__ == "__main__":
    rospy.init_node("hw_kinova_faults_check")
    rostest.rosrun("jaco_teleop_tests", "hw_kinova_faults", HwKinovaFaults, sys.argv)
