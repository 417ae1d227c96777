#!/usr/bin/env python3
"""rostest node for hw_kinova_ros.test: hw_interface type:=kinova_ros against fake_kinova_ros_driver.py (10 Hz
joint states, deg/s velocity points). Phases, each measured against the fake's own joint states and printed:
home_on_start used the driver's in/home_arm; a joint velocity command moves the fake's joints at the commanded
rad/s (and reaches it in deg/s at ~100 Hz) while our /joint_states follow them between the 10 Hz samples; the
watchdog zeroes the stream; /hw_interface/home brings the fake home; the gripper command closes its fingers; the
fake killed, /joint_states stop within state_timeout plus a margin."""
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
from std_msgs.msg import Float64, Float64MultiArray
from std_srvs.srv import Trigger

from jaco_hw_interface.kinova_ros_msgs import JointVelocity

DRIVER = "/j2n6s300_driver"
ARM = [f"j2n6s300_joint_{i}" for i in range(1, 7)]
FINGER = "j2n6s300_joint_finger_1"
COMMAND = np.array([0.2, 0.0, -0.1, 0.0, 0.0, 0.0])  # [rad/s]
POINT = 0.01  # [s] one velocity point drives the fake this long
SPEED_TOLERANCE = 0.05  # relative: the points queued at the window's ends (a few of ~170)
FOLLOW_TOLERANCE = 0.2 * 0.03  # [rad] our /joint_states vs the fake's sample: 30 ms at the fastest joint
STOP_BOUND = 0.05 + 0.2 / 15.0 + 0.02 + 0.02  # [s] watchdog + deceleration + two periods + transport
# [rad] the plan ends on our estimate, which misses the points still in flight when a driver sample is taken
# (speed x transport delay: 0.3 mrad idle, 3 mrad measured with a load average of 15 on 2 cores)
HOME_TOLERANCE = 0.01
DEATH_MARGIN = 0.05  # [s] beyond state_timeout for the last /joint_states after the fake is killed


def unwrap(rows):
    return np.unwrap(np.array(rows), axis=0)


class HwKinovaRos(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.ours, self.driver, self.points = [], [], []  # (arrival [s], stamp [s], positions...)
        self.home = np.array(rospy.get_param("/hw_interface/home"))
        self.state_timeout = rospy.get_param("/hw_interface/kinova_ros/state_timeout")
        rospy.Subscriber("/joint_states", JointState, self.on_ours, queue_size=200, tcp_nodelay=True)
        rospy.Subscriber(f"{DRIVER}/out/joint_state", JointState, self.on_driver, queue_size=20)
        rospy.Subscriber(f"{DRIVER}/in/joint_velocity", JointVelocity, self.on_point, queue_size=200,
                         tcp_nodelay=True)
        self.pub = rospy.Publisher("/joint_group_velocity_controller/command", Float64MultiArray, queue_size=1)
        self.gripper = rospy.Publisher("/gripper/command", Float64, queue_size=1)
        deadline = time.time() + 40.0
        while not (self.ours and self.driver) and time.time() < deadline and not rospy.is_shutdown():
            time.sleep(0.05)
        self.assertTrue(self.ours and self.driver, "no /joint_states or driver joint states within 40 s")
        while self.pub.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.05)

    def on_ours(self, msg):
        index = [msg.name.index(n) for n in ARM + [FINGER]]
        with self.lock:
            self.ours.append((time.time(), msg.header.stamp.to_sec(), [msg.position[i] for i in index]))

    def on_driver(self, msg):
        with self.lock:
            self.driver.append((time.time(), msg.header.stamp.to_sec(), [msg.position[msg.name.index(n)] for n in ARM]))

    def on_point(self, msg):
        with self.lock:
            self.points.append((time.time(), [getattr(msg, f"joint{i}") for i in range(1, 8)]))

    def _rows(self, rows, start, end=np.inf):
        with self.lock:
            return [r for r in rows if start <= r[0] <= end]

    def _stream(self, seconds):
        """The command at 100 Hz for ``seconds``; returns the wall time of the last one."""
        end = time.time() + seconds
        while time.time() < end:
            sent = time.time()
            self.pub.publish(Float64MultiArray(data=list(COMMAND)))
            time.sleep(0.01)
        return sent

    def _home_on_start(self):
        first = np.array(self.ours[0][2][:6])
        error = np.max(np.abs(first - self.home))
        print(f"[kinova_ros] first /joint_states {error * 1e3:.2f} mrad from home (fake started 0.3 rad away)")
        self.assertLess(error, 2e-3, "home_on_start did not bring the arm home through in/home_arm")

    def _velocity(self):
        start = time.time()
        last = self._stream(2.0)
        driver = self._rows(self.driver, start + 0.3, last)
        self.assertGreaterEqual(len(driver), 12, f"only {len(driver)} driver states in 1.7 s")
        stamps = np.array([r[1] for r in driver])
        q = unwrap([r[2] for r in driver])
        points = self._rows(self.points, start + 0.3, last)
        deg = np.median([p[1][0] for p in points])
        interval = np.median(np.diff([p[0] for p in points]))
        print(f"[kinova_ros] in/joint_velocity: joint1 median {deg:.4f} deg/s (expected {np.degrees(COMMAND[0]):.4f}),"
              f" median interval {interval * 1e3:.1f} ms")
        self.assertAlmostEqual(deg, np.degrees(COMMAND[0]), delta=1e-3)
        self.assertLess(interval, 0.03, "the stream is far below 100 Hz")  # sanity only: the machine is shared
        # each point drives the fake for 10 ms: its travel over the points it received, whatever the loop's pace
        received = len(self._rows(self.points, stamps[0], stamps[-1]))
        for joint in (0, 2):
            fitted = np.polyfit(stamps, q[:, joint], 1)[0]
            per_point = (q[-1, joint] - q[0, joint]) / (received * POINT)
            print(f"[kinova_ros] joint {joint + 1}: fake moved {per_point:.4f} rad/s per 10 ms point received "
                  f"(commanded {COMMAND[joint]:.4f}; {fitted:.4f} rad/s over time with {received} points in "
                  f"{stamps[-1] - stamps[0]:.2f} s)")
            self.assertAlmostEqual(per_point, COMMAND[joint], delta=SPEED_TOLERANCE * abs(COMMAND[joint]))
        ours = self._rows(self.ours, start + 0.3, last)
        our_stamps = np.array([r[1] for r in ours])
        our_q = unwrap([r[2][:6] for r in ours])
        worst = max(abs(np.interp(s, our_stamps, our_q[:, j]) - q[k, j]) for k, s in enumerate(stamps) for j in (0, 2))
        print(f"[kinova_ros] our /joint_states vs the fake's samples: worst {worst * 1e3:.2f} mrad "
              f"({len(ours)} of ours, {len(driver)} of the fake's)")
        self.assertLess(worst, FOLLOW_TOLERANCE)
        gap = np.max(np.diff([r[0] for r in ours]))
        print(f"[kinova_ros] /joint_states: {len(ours) / (last - start - 0.3):.1f} Hz from the fake's 10 Hz, longest "
              f"gap {gap * 1e3:.0f} ms (the regulator's joint_state_timeout: 100 ms)")
        self.assertLess(gap, 0.1)
        return last

    def _watchdog(self, last_command):
        time.sleep(0.6)
        zeros = [p[0] for p in self._rows(self.points, last_command) if not any(p[1])]
        self.assertTrue(zeros, "no zero velocity point after the commands stopped")
        print(f"[kinova_ros] watchdog: zero point {(zeros[0] - last_command) * 1e3:.1f} ms after the last command "
              f"(bound {STOP_BOUND * 1e3:.0f})")
        self.assertLess(zeros[0] - last_command, STOP_BOUND)
        a, b = self._rows(self.driver, last_command + 0.3)[-2:]
        self.assertLess(np.max(np.abs(np.array(a[2]) - b[2])), 1e-6, "the fake still moves")

    def _home(self):
        response = rospy.ServiceProxy("/hw_interface/home", Trigger)()
        self.assertTrue(response.success, response.message)
        duration = float(response.message.split()[1])
        time.sleep(duration + 1.0)
        q = np.array(self._rows(self.driver, 0.0)[-1][2])
        error = np.max(np.abs(np.angle(np.exp(1j * (q - self.home)))))
        print(f"[kinova_ros] /hw_interface/home ({duration:.2f} s): the fake ends {error * 1e3:.2f} mrad from home "
              f"(per joint {np.round(np.angle(np.exp(1j * (q - self.home))) * 1e3, 2)} mrad)")
        self.assertLess(error, HOME_TOLERANCE)

    def _gripper(self):
        for _ in range(5):
            self.gripper.publish(Float64(1.0))
            time.sleep(0.05)
        time.sleep(1.0)
        finger = self._rows(self.ours, 0.0)[-1][2][6]
        print(f"[kinova_ros] gripper 1.0: our {FINGER} at {finger:.3f} rad (URDF closed 1.51)")
        self.assertAlmostEqual(finger, 1.51, delta=0.02)

    def _driver_dies(self):
        master = rosgraph.Master(rospy.get_name())
        pid = xmlrpc.client.ServerProxy(master.lookupNode(DRIVER)).getPid(rospy.get_name())[2]
        killed = time.time()
        os.kill(pid, signal.SIGKILL)
        time.sleep(1.5)
        last = self._rows(self.ours, 0.0)[-1][0]
        print(f"[kinova_ros] driver killed: last /joint_states {(last - killed) * 1e3:.0f} ms later "
              f"(state_timeout {self.state_timeout * 1e3:.0f} ms + {DEATH_MARGIN * 1e3:.0f})")
        self.assertLess(last - killed, self.state_timeout + DEATH_MARGIN)

    def test_through_the_kinova_ros_driver(self):
        self._home_on_start()
        self._watchdog(self._velocity())
        self._home()
        self._gripper()
        self._driver_dies()


if __name__ == "__main__":
    rospy.init_node("hw_kinova_ros_check")
    rostest.rosrun("jaco_teleop_tests", "hw_kinova_ros", HwKinovaRos, sys.argv)
