#!/usr/bin/env python3
"""rostest node: publishes random joint states and checks tf (robot_state_publisher) against our FK."""
import math
import os
import sys
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from sensor_msgs.msg import JointState

from jaco_description.model_paths import BASE_LINK, TIP_LINK
from jaco_hand_teleop.kinematic_chain import KinematicChain


class TfMatchesFk(unittest.TestCase):
    def test_tool_frame(self):
        chain = KinematicChain.from_urdf_string(rospy.get_param("/robot_description"), BASE_LINK, TIP_LINK)
        buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(buffer)
        pub = rospy.Publisher("/joint_states", JointState, queue_size=1)
        rng = np.random.default_rng(5)
        worst_p = worst_r = 0.0
        for _ in range(5):
            q = rng.uniform(0.9, 5.3, 6)
            msg = JointState(name=list(chain.joint_names) + [f"j2n6s300_joint_finger_{k}" for k in (1, 2, 3)],
                             position=list(q) + [0.0, 0.0, 0.0])
            deadline = rospy.Time.now() + rospy.Duration(10)
            found = None
            while not rospy.is_shutdown() and rospy.Time.now() < deadline:
                msg.header.stamp = rospy.Time.now()
                pub.publish(msg)
                rospy.sleep(0.1)
                try:
                    t = buffer.lookup_transform(BASE_LINK, TIP_LINK, rospy.Time(0))
                except tf2_ros.TransformException:
                    continue
                if t.header.stamp >= msg.header.stamp:
                    found = t
                    break
            self.assertIsNotNone(found, "no tf from robot_state_publisher within 10 s")
            fk = chain.fk(q)
            p = found.transform.translation
            r = found.transform.rotation
            worst_p = max(worst_p, float(np.linalg.norm(fk[:3, 3] - [p.x, p.y, p.z])))
            # angle between the quaternion from tf and FK's rotation
            x, y, z, w = r.x, r.y, r.z, r.w
            rot = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
            worst_r = max(worst_r, math.acos(max(-1.0, min(1.0, (np.trace(rot.T @ fk[:3, :3]) - 1) / 2))))
        rospy.loginfo("tf vs FK: worst position error %.3g m, rotation %.3g rad", worst_p, worst_r)
        self.assertLess(worst_p, 1e-5)
        self.assertLess(worst_r, 1e-4)


if __name__ == "__main__":
    rospy.init_node("description_tf_check")
    rostest.rosrun("jaco_hand_teleop", "tf_matches_fk", TfMatchesFk, sys.argv)
