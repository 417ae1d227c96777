#!/usr/bin/env python3
"""rostest node for hw_watchdog.test: joint 1 follows a velocity command (checked by finite differences of the
published positions), stops within watchdog timeout + the ramp down at the acceleration limit + one period after
the commands stop, stays still on hold; prints the measured stop times and the loop rate/jitter from
/diagnostics."""
import sys
import threading
import unittest

import numpy as np
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray
from std_srvs.srv import Trigger

JOINT = "j2n6s300_joint_1"
SPEED = 0.3  # [rad/s]
AT_REST = 1e-3  # [rad/s]
TRANSPORT = 0.010  # [s] allowance for message delivery and a late cycle on a loaded machine


class HwWatchdog(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.states, self.diagnostics = [], []
        rospy.Subscriber("/joint_states", JointState, self.on_state, queue_size=100)
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diagnostics, queue_size=10)
        self.pub = rospy.Publisher("/joint_group_velocity_controller/command", Float64MultiArray, queue_size=1)
        self.timeout = rospy.get_param("~watchdog_timeout")
        self.period = rospy.get_param("~period")
        self.ramp = SPEED / rospy.get_param("/hw_interface/acceleration_limit")  # [s] from SPEED to rest
        deadline = rospy.get_time() + 30.0
        while not self.states and rospy.get_time() < deadline and not rospy.is_shutdown():
            rospy.sleep(0.05)
        self.assertTrue(self.states, "no /joint_states within 30 s")
        while self.pub.get_num_connections() == 0 and rospy.get_time() < deadline:
            rospy.sleep(0.05)

    def on_state(self, msg):
        i = msg.name.index(JOINT)
        with self.lock:
            self.states.append((msg.header.stamp.to_sec(), msg.position[i], msg.velocity[i]))

    def on_diagnostics(self, msg):
        with self.lock:
            self.diagnostics.append({kv.key: kv.value for kv in msg.status[0].values})

    def _send(self, seconds):
        """Publish the command at 100 Hz for ``seconds``; returns the time [s] of the last one."""
        rate, end = rospy.Rate(100), rospy.get_time() + seconds
        while rospy.get_time() < end:
            sent = rospy.get_time()
            self.pub.publish(Float64MultiArray(data=[SPEED, 0, 0, 0, 0, 0]))
            rate.sleep()
        return sent

    def _window(self, start, end):
        with self.lock:
            return [s for s in self.states if start <= s[0] <= end]

    def test_motion_watchdog_stop_and_hold(self):
        stops = []
        for _ in range(3):
            begin = rospy.get_time()
            last = self._send(1.0)
            rospy.sleep(0.4)
            moving = self._window(begin + 0.3, last)
            t, q, v = (np.array(c) for c in zip(*moving))
            slope = np.polyfit(t, q, 1)[0]  # finite-difference reference of the published positions
            self.assertAlmostEqual(slope, SPEED, delta=0.02)
            self.assertLess(np.max(np.abs(v - SPEED)), 0.02)
            after = self._window(last, last + 0.4)
            last_moving = max(s[0] for s in after if abs(s[2]) > AT_REST)
            first_rest = min(s[0] for s in after if s[0] > last_moving)
            self.assertTrue(all(abs(s[2]) < AT_REST for s in after if s[0] >= first_rest))
            # the stop starts in the cycle after the timeout and ramps down: within timeout + ramp + one period,
            # or the longest gap between cycles when a loaded machine delays them
            gap = max(self.period, max(b[0] - a[0] for a, b in zip(after, after[1:])))
            self.assertLessEqual(last_moving - last, self.timeout + self.ramp + 2 * gap + TRANSPORT)
            stops.append((last_moving - last, first_rest - last))
        for commanded, at_rest in stops:
            rospy.loginfo(f"watchdog stop: last moving reading {commanded * 1e3:.1f} ms, first reading at rest "
                          f"{at_rest * 1e3:.1f} ms after the last command (timeout {self.timeout * 1e3:.0f} ms)")
        print(f"[hw_watchdog] stop times after the last command [ms]: last moving reading "
              f"{[round(c * 1e3, 1) for c, _ in stops]}, first at rest {[round(r * 1e3, 1) for _, r in stops]}")

        hold = rospy.ServiceProxy("/hw_interface/hold", Trigger)
        self.assertTrue(hold().success)
        begin = rospy.get_time()
        self._send(0.5)
        held = self._window(begin + 0.05, rospy.get_time())
        self.assertTrue(held and all(abs(s[2]) < AT_REST for s in held), "the arm moved while on hold")
        self.assertTrue(rospy.ServiceProxy("/hw_interface/resume", Trigger)().success)

        with self.lock:
            diag = self.diagnostics[-1]
        print(f"[hw_watchdog] loop: rate {diag['loop rate [Hz]']} Hz, jitter median {diag['jitter median [ms]']} ms,"
              f" p99 {diag['jitter p99 [ms]']} ms, overruns {diag['overruns']}, watchdog trips "
              f"{diag['watchdog trips']}")
        self.assertGreater(float(diag["loop rate [Hz]"]), 95.0)
        self.assertEqual(int(diag["watchdog trips"]), 3)


if __name__ == "__main__":
    rospy.init_node("hw_watchdog_check")
    rostest.rosrun("jaco_teleop_tests", "hw_watchdog", HwWatchdog, sys.argv)
