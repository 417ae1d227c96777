#!/usr/bin/env python3
"""rostest node for hw_extreme_commands.test: publishes extreme commands to the running hw_interface (PyBullet
Jaco with gravity and the table) and checks what the arm did on /joint_states: no joint faster than its URDF limit
(reported velocities and finite differences of the positions over their stamps, 1 % tolerance), accelerations near
the configured limit, 1e9 / 1e300 / -1e9 rad/s and a trajectory 100 rad away refused (counted in /diagnostics)
with the arm at rest after the watchdog stop. Prints the measured figures."""
import sys
import threading
import unittest

import numpy as np
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from jaco_hand_teleop.urdf_model import load_urdf_file
from jaco_hw_interface.jaco_defaults import JACO_ARM_JOINTS, JACO_FINGER_JOINTS
from jaco_hw_interface.robot_limits import RobotLimits

SPEED_TOLERANCE = 1.01  # [-] measured / URDF limit
# [-] measured / configured acceleration: 1.10 in the unit tests on simulated time; on wall time a late cycle
# shifts the ramp within the 10 ms samples
ACCELERATION_TOLERANCE = 1.5
AT_REST = 1e-3          # [rad/s]
TRANSPORT = 0.03        # [s] message delivery and late cycles on a loaded machine


class HwExtremeCommands(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.states, self.rejected, self.loop_rate = [], 0, 0.0
        self.limits = RobotLimits.from_urdf(load_urdf_file(rospy.get_param("~urdf")), JACO_ARM_JOINTS,
                                            JACO_FINGER_JOINTS).arm
        self.acceleration = rospy.get_param("/hw_interface/acceleration_limit")
        self.timeout = rospy.get_param("/hw_interface/watchdog_timeout")
        rospy.Subscriber("/joint_states", JointState, self.on_state, queue_size=200)
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diagnostics, queue_size=10)
        self.pub = rospy.Publisher("/joint_group_velocity_controller/command", Float64MultiArray, queue_size=1)
        self.trajectory_pub = rospy.Publisher("/joint_trajectory", JointTrajectory, queue_size=1)
        deadline = rospy.get_time() + 30.0
        while not self.states and rospy.get_time() < deadline and not rospy.is_shutdown():
            rospy.sleep(0.05)
        self.assertTrue(self.states, "no /joint_states within 30 s")
        while (self.pub.get_num_connections() == 0 or self.trajectory_pub.get_num_connections() == 0) \
                and rospy.get_time() < deadline:
            rospy.sleep(0.05)

    def on_state(self, msg):
        index = [msg.name.index(name) for name in self.limits.names]
        with self.lock:
            self.states.append((msg.header.stamp.to_sec(), [msg.position[i] for i in index],
                                [msg.velocity[i] for i in index]))

    def on_diagnostics(self, msg):
        values = {kv.key: kv.value for kv in msg.status[0].values}
        with self.lock:
            self.rejected = int(values.get("rejected_commands", self.rejected))
            self.loop_rate = float(values.get("loop rate [Hz]", self.loop_rate))

    def _send(self, seconds, command):
        """Publish ``command(elapsed)`` at 100 Hz for ``seconds``; returns the time [s] of the last one."""
        rate, start = rospy.Rate(100), rospy.get_time()
        sent = start
        while rospy.get_time() < start + seconds and not rospy.is_shutdown():
            sent = rospy.get_time()
            self.pub.publish(Float64MultiArray(data=list(command(sent - start))))
            rate.sleep()
        return sent

    def _window(self, start, end):
        with self.lock:
            picked = [s for s in self.states if start <= s[0] <= end]
        return (np.array([s[0] for s in picked]), np.array([s[1] for s in picked]),
                np.array([s[2] for s in picked]))

    def _figures(self, stamps, positions, velocities):
        """(max |v|/limit reported, from position differences, max |acceleration| [rad/s^2] from positions)."""
        dt = np.diff(stamps)
        keep = dt > 1e-4  # a repeated stamp carries no difference
        differenced = np.diff(positions, axis=0)[keep] / dt[keep, None]
        acceleration = np.diff(differenced, axis=0) / dt[keep][1:, None]
        return (float(np.max(np.abs(velocities) / self.limits.velocity)),
                float(np.max(np.abs(differenced) / self.limits.velocity)), float(np.max(np.abs(acceleration))))

    def _rejected_now(self):
        rospy.sleep(1.2)  # /diagnostics at 2 Hz (the .test sets it): one fresh report
        with self.lock:
            return self.rejected

    def test_extreme_commands_keep_the_arm_within_its_limits(self):
        top = 1.49 * self.limits.velocity  # the most that is accepted (scaled to the limits)
        begin = rospy.get_time()
        self._send(2.0, lambda t: top * (1 if int(t / 0.2) % 2 else -1))  # full speed, reversing every 0.2 s
        reversing = self._figures(*self._window(begin, rospy.get_time()))
        single = np.zeros(self.limits.count)
        single[1] = top[1]
        begin = rospy.get_time()
        last_accepted = self._send(1.5, lambda t: single)  # joint 2 alone at full speed
        rospy.sleep(0.5)
        alone = self._figures(*self._window(begin, rospy.get_time()))
        before = self._rejected_now()

        begin = rospy.get_time()
        cruise = 0.5 * self.limits.velocity
        last_accepted = self._send(0.5, lambda t: cruise)
        for absurd in (1e9, 1e300, -1e9):  # refused: the watchdog stops the arm
            self._send(0.3, lambda t: absurd * np.ones(self.limits.count))
        end = rospy.get_time()
        refusing = self._figures(*self._window(begin, end))
        stamps, _, velocities = self._window(last_accepted, end)
        moving = stamps[np.any(np.abs(velocities) > AT_REST, axis=1)]
        stop = float(moving.max() - last_accepted) if moving.size else 0.0
        ramp = float(np.max(cruise)) / self.acceleration
        gap = float(np.max(np.diff(stamps)))  # [s] the longest wait for a cycle (a loaded machine delays them)

        with self.lock:
            q = np.array(self.states[-1][1])
        goal = JointTrajectory(joint_names=list(self.limits.names))
        goal.points = [JointTrajectoryPoint(positions=list(q + 100.0), time_from_start=rospy.Duration(1.0))]
        self.trajectory_pub.publish(goal)
        begin = rospy.get_time()
        rospy.sleep(1.0)
        _, positions, _ = self._window(begin, rospy.get_time())
        after = self._rejected_now()

        for name, (reported, differenced, acceleration) in (("reversing", reversing), ("joint 2 alone", alone),
                                                            ("refusing", refusing)):
            print(f"[hw_extreme_commands] {name}: max speed/limit reported {reported:.4f}, from positions "
                  f"{differenced:.4f}; max acceleration {acceleration:.1f} rad/s^2 (limit {self.acceleration:g})")
        print(f"[hw_extreme_commands] refused {after - before} commands; at rest {stop * 1e3:.0f} ms after the last "
              f"accepted one (watchdog {self.timeout * 1e3:.0f} ms + ramp {ramp * 1e3:.0f} ms; longest cycle gap "
              f"{gap * 1e3:.0f} ms, loop rate {self.loop_rate:.1f} Hz)")
        for reported, differenced, _ in (reversing, alone, refusing):
            self.assertLessEqual(reported, SPEED_TOLERANCE)
            self.assertLessEqual(differenced, SPEED_TOLERANCE)
        for _, _, acceleration in (reversing, refusing):  # no contact in these
            self.assertLessEqual(acceleration, self.acceleration * ACCELERATION_TOLERANCE)
        self.assertGreaterEqual(after - before, 4)  # each absurd kind at least once, and the trajectory
        # the stop is seen in the cycles after the timeout: late cycles on a loaded machine delay it by their gap
        self.assertLessEqual(stop, self.timeout + ramp + 2 * gap + TRANSPORT)
        self.assertLess(np.max(np.abs(positions - q)), 1e-3, "the arm moved on a refused trajectory")


if __name__ == "__main__":
    rospy.init_node("hw_extreme_commands_check")
    rostest.rosrun("jaco_teleop_tests", "hw_extreme_commands", HwExtremeCommands, sys.argv)
