#!/usr/bin/env python3
"""rostest node for regulator_stall_and_nan.test: this node is the hand (30 Hz, a palm moving to and fro); while
the simulated tool moves it stops the regulator process for 2 s (SIGSTOP, SIGCONT), later sends 0.3 s of NaN
palms. Joint accelerations measured on /joint_states (the simulated arm) stay within the configured limits: the
regulator's joint_acceleration_limit whenever a joint speeds up after the stall or the NaN, hw_interface's
acceleration_limit everywhere (its watchdog stops the arm during the stall); both faults stop the arm and the
regulator tracks again afterwards. Prints the measured figures."""
import os
import signal
import sys
import threading
import unittest
import xmlrpc.client

import numpy as np
import rosgraph
import rosnode
import rospy
import rostest
from sensor_msgs.msg import JointState

from jaco_description.model_paths import BASE_LINK, TIP_LINK, urdf_path
from jaco_hand_teleop.hand_msg_conversion import to_msg
from jaco_hand_teleop.hand_observation import HandObservation
from jaco_hand_teleop.kinematic_chain import KinematicChain
from jaco_hand_teleop.msg import HandObservation as HandObservationMsg
from jaco_hand_teleop.msg import TeleopStatus

CAMERA_RATE = 30.0                       # [Hz]
FRAME = "camera_depth_optical_frame"
PALM0 = np.array([0.0, 0.0, 0.8])        # [m, optical]
DIRECTION = np.array([-1.0, -1.0, 0.0]) / np.sqrt(2.0)
PALM_SPEED, STROKE = 0.4, 0.6            # [m/s], [s] out and back: the tool asked for more than its 0.15 m/s cap
WINDOW = 0.1                             # [s] accelerations from velocity differences over this time
AT_REST = 0.01                           # [rad/s]
MOVING = 0.1                             # [rad/s]
RESTS_WITHIN = 1.0                       # [s]
SLACK = 1.2                              # measured on a simulated arm: 20 % for its dynamics and the stamps


class RegulatorStallAndNan(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.chain = KinematicChain.from_urdf_file(urdf_path("j2n6s300"), BASE_LINK, TIP_LINK)
        self.states, self.status = [], []
        rospy.Subscriber("/joint_states", JointState, self.on_joints, queue_size=100)
        rospy.Subscriber("/regulator/status", TeleopStatus, self.on_status, queue_size=100)
        self.hand_pub = rospy.Publisher("/hand", HandObservationMsg, queue_size=1)
        self.mode = "still"
        self.mode_since = 0.0

    def on_joints(self, msg):
        names = self.chain.joint_names
        if all(n in msg.name for n in names) and len(msg.velocity) == len(msg.name):
            idx = [msg.name.index(n) for n in names]
            with self.lock:
                self.states.append((msg.header.stamp.to_sec(), np.array([msg.velocity[i] for i in idx]),
                                    np.array([msg.position[i] for i in idx])))

    def on_status(self, msg):
        with self.lock:
            self.status.append((rospy.get_time(), msg.state, msg.message))

    def palm(self, now):
        if self.mode == "still":
            return self.rest_palm
        if self.mode == "nan":
            return np.array([np.nan, 0.0, 0.8])
        phase = (now - self.mode_since) % (2 * STROKE)
        return self.rest_palm + DIRECTION * PALM_SPEED * min(phase, 2 * STROKE - phase)

    def set_mode(self, mode):
        if mode == "still" and self.mode == "moving":
            self.rest_palm = self.palm(rospy.get_time())
        self.mode, self.mode_since = mode, rospy.get_time()

    def publish_hand(self, _event):
        now = rospy.get_time()
        obs = HandObservation(stamp=now, present=True, position=self.palm(now), confidence=1.0,
                              open_confidence=1.0)
        self.hand_pub.publish(to_msg(obs, FRAME, rospy.Time.from_sec(now)))

    def wait_for_state(self, state, timeout):
        deadline = rospy.get_time() + timeout
        while rospy.get_time() < deadline and not rospy.is_shutdown():
            with self.lock:
                if self.status and self.status[-1][1] == state:
                    return rospy.get_time()
            rospy.sleep(0.02)
        self.fail(f"no status {state} within {timeout} s (last: {self.status[-1:] })")

    def wait_until_moving(self, timeout):
        """Until some joint turns faster than MOVING (the tool follows the palm), at most ``timeout`` [s]."""
        deadline = rospy.get_time() + timeout
        while rospy.get_time() < deadline and not rospy.is_shutdown():
            with self.lock:
                if self.states and np.max(np.abs(self.states[-1][1])) > MOVING:
                    return
            rospy.sleep(0.02)
        self.fail(f"the arm did not move within {timeout} s")

    def regulator_pid(self):
        master = rosgraph.Master("/regulator_stall_check")
        uri = rosnode.get_api_uri(master, "/regulator")
        return xmlrpc.client.ServerProxy(uri).getPid("/regulator_stall_check")[2]

    def test_stall_and_nan_stay_within_the_acceleration_limits(self):
        accel_limit = rospy.get_param("/regulator/joint_acceleration_limit")
        stop_limit = rospy.get_param("/hw_interface/acceleration_limit",
                                     rospy.get_param("/regulator/stop_deceleration"))
        self.rest_palm = PALM0.copy()
        rospy.Timer(rospy.Duration(1.0 / CAMERA_RATE), self.publish_hand)
        self.wait_for_state(TeleopStatus.TRACKING, 30.0)
        self.set_mode("moving")
        self.wait_until_moving(10.0)
        pid = self.regulator_pid()
        t_stop = rospy.get_time()
        os.kill(pid, signal.SIGSTOP)
        rospy.sleep(2.0)
        os.kill(pid, signal.SIGCONT)
        t_cont = rospy.get_time()
        rospy.sleep(2.5)
        t_nan = rospy.get_time()
        self.set_mode("nan")
        rospy.sleep(0.3)
        t_nan_end = rospy.get_time()
        self.set_mode("still")
        self.wait_for_state(TeleopStatus.TRACKING, 5.0)
        t_back = rospy.get_time()
        self.set_mode("moving")
        self.wait_until_moving(10.0)
        rospy.sleep(0.5)
        t_end = rospy.get_time()

        with self.lock:
            times = np.array([s[0] for s in self.states])
            velocity = np.array([s[1] for s in self.states])
            position = np.array([s[2] for s in self.states])
            status = list(self.status)
        keep = (times > t_stop - 1.0) & (times < t_end)
        times, velocity, position = times[keep], velocity[keep], position[keep]
        later = np.searchsorted(times, times + WINDOW)   # each sample with the first one WINDOW later
        first = np.flatnonzero(later < len(times))
        later = later[first]
        accel = (velocity[later] - velocity[first]) / (times[later] - times[first])[:, None]
        mid = 0.5 * (times[later] + times[first])
        speeding_up = np.abs(velocity[later]) > np.abs(velocity[first]) + 1e-4

        def window(a, b):
            return (mid > a) & (mid < b)

        def rest_after(t0, t1):
            at_rest = [t for t, v in zip(times, velocity) if t0 < t < t1 and np.max(np.abs(v)) < AT_REST]
            return (at_rest[0] - t0) if at_rest else float("nan")

        def tool_travel(t0, t1):
            i, j = np.searchsorted(times, t0), np.searchsorted(times, t1) - 1
            return float(np.linalg.norm(self.chain.fk(position[j])[:3, 3] - self.chain.fk(position[i])[:3, 3]))

        stall_rest, nan_rest = rest_after(t_stop, t_cont), rest_after(t_nan, t_nan_end + 1.0)
        resume = window(t_cont, t_nan) | window(t_nan_end, t_end)
        up = np.abs(accel)[resume[:, None] & speeding_up]     # per joint, where that joint speeds up
        worst_resume = float(np.max(up)) if up.size else 0.0
        worst = float(np.max(np.abs(accel)))
        moving_before = float(np.max(np.abs(velocity[times < t_stop][-1])))
        moving_after = float(np.max(np.abs(velocity[(times > t_back) & (times < t_end)])))
        states_after_cont = [s for t, s, _ in status if t_cont < t < t_nan]
        rospy.loginfo("stall and NaN: speeding up after SIGCONT/NaN max %.2f rad/s^2 (limit %.1f), any %.2f "
                      "rad/s^2 (hw limit %.1f); SIGSTOP: at rest after %.0f ms, tool %.1f mm; NaN: at rest after "
                      "%.0f ms, tool %.1f mm; joint speed before the stall %.2f rad/s, after the NaN %.2f rad/s; "
                      "states after SIGCONT %s",
                      worst_resume, accel_limit, worst, stop_limit, 1e3 * stall_rest,
                      1e3 * tool_travel(t_stop, t_stop + stall_rest), 1e3 * nan_rest,
                      1e3 * tool_travel(t_nan, t_nan + nan_rest), moving_before, moving_after,
                      sorted(set(states_after_cont)))
        self.assertIn(TeleopStatus.TRACKING, states_after_cont, "no tracking after SIGCONT")
        # both stop (the times are printed: on a busy machine they measure the machine; the unit tests bound them)
        self.assertLess(stall_rest, RESTS_WITHIN)
        self.assertLess(nan_rest, RESTS_WITHIN)
        self.assertLessEqual(worst_resume, SLACK * accel_limit)
        self.assertLessEqual(worst, SLACK * stop_limit)


if __name__ == "__main__":
    rospy.init_node("regulator_stall_check")
    rostest.rosrun("jaco_teleop_tests", "regulator_stall_check", RegulatorStallAndNan, sys.argv)
