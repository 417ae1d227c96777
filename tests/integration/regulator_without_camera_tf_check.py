#!/usr/bin/env python3
"""rostest node: the scripted hand in a frame nobody connects to the robot's tf: the regulator never moves the
arm (every joint velocity command is zero), its status names the missing transform, and it publishes no tf."""
import sys
import unittest

import numpy as np
import rospy
import rostest
from std_msgs.msg import Float64MultiArray
from tf2_msgs.msg import TFMessage

from jaco_hand_teleop.msg import TeleopStatus


class RegulatorWithoutCameraTf(unittest.TestCase):
    def test_arm_stays_stopped_and_says_why(self):
        log = {"command": [], "status": [], "tf": []}
        rospy.Subscriber("/joint_group_velocity_controller/command", Float64MultiArray,
                         lambda m: log["command"].append(np.abs(m.data).max() if m.data else 0.0), queue_size=200)
        rospy.Subscriber("/regulator/status", TeleopStatus, lambda m: log["status"].append(m), queue_size=50)
        for topic in ("/tf", "/tf_static"):
            rospy.Subscriber(topic, TFMessage, lambda m: log["tf"].extend(t.child_frame_id for t in m.transforms))
        until = rospy.get_time() + rospy.get_param("~duration")
        while not rospy.is_shutdown() and rospy.get_time() < until:
            rospy.sleep(0.1)
        self.assertGreater(len(log["command"]), 100, "the regulator sent too few commands")
        self.assertEqual(max(log["command"]), 0.0, "the arm was commanded to move without a camera pose")
        messages = {m.message for m in log["status"] if m.state_name == "error"}
        rospy.loginfo("regulator without camera tf: %d zero commands; error messages: %s", len(log["command"]),
                      messages)
        self.assertTrue(any("nowhere_optical_frame" in m and "no tf" in m for m in messages), messages)
        self.assertNotIn("nowhere_optical_frame", log["tf"], "the regulator published the camera frame itself")


if __name__ == "__main__":
    rospy.init_node("regulator_without_camera_tf_check")
    rostest.rosrun("jaco_teleop_tests", "regulator_without_camera_tf_check", RegulatorWithoutCameraTf, sys.argv)
