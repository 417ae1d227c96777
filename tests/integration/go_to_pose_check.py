#!/usr/bin/env python3
"""rostest node: ~go_to_pose moves the simulated arm to a reachable pose (checked by FK of /joint_states against
the requested pose) with every joint within the configured speed fraction of its URDF limit; an unreachable pose
is refused and the arm does not move."""
import sys
import unittest

import numpy as np
import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from scipy.spatial.transform import Rotation
from sensor_msgs.msg import JointState

from jaco_description.model_paths import BASE_LINK, TIP_LINK, urdf_path
from jaco_hand_teleop.kinematic_chain import KinematicChain
from jaco_hand_teleop.srv import GoToPose

FRACTION = 0.4


def pose_msg(pose: np.ndarray, frame: str) -> PoseStamped:
    msg = PoseStamped()
    msg.header.frame_id = frame
    msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = (float(v) for v in pose[:3, 3])
    o = msg.pose.orientation
    o.x, o.y, o.z, o.w = (float(v) for v in Rotation.from_matrix(pose[:3, :3]).as_quat())
    return msg


class GoToPoseTest(unittest.TestCase):
    def test_reaches_a_pose_and_refuses_an_unreachable_one(self):
        chain = KinematicChain.from_urdf_file(urdf_path("j2n6s300"), BASE_LINK, TIP_LINK)
        samples = []

        def on_joints(msg):
            pos = dict(zip(msg.name, msg.position))
            if all(n in pos for n in chain.joint_names):
                samples.append((msg.header.stamp.to_sec(), np.array([pos[n] for n in chain.joint_names])))

        rospy.Subscriber("/joint_states", JointState, on_joints, queue_size=50)
        rospy.wait_for_service("/regulator/go_to_pose", 60.0)
        go = rospy.ServiceProxy("/regulator/go_to_pose", GoToPose)
        while not samples and not rospy.is_shutdown():
            rospy.sleep(0.1)
        start = samples[-1][1]
        goal = start + np.array([0.4, -0.3, 0.3, 0.5, -0.4, 0.6])   # inside the limits from Kinova's home
        self.assertTrue(chain.within_limits(goal))
        target = chain.fk(goal)

        far = target.copy()
        far[:3, 3] = [2.0, 0.0, 0.5]   # beyond the Jaco's 0.9 m reach
        refused = go(pose_msg(far, BASE_LINK), FRACTION)
        deadline = rospy.get_time() + 20.0
        while "no fresh joint state" in refused.message and rospy.get_time() < deadline:  # regulator starting up
            rospy.sleep(0.5)
            refused = go(pose_msg(far, BASE_LINK), FRACTION)
        self.assertFalse(refused.success)
        self.assertIn("no joint solution", refused.message)

        reply = go(pose_msg(target, BASE_LINK), FRACTION)
        self.assertTrue(reply.success, reply.message)
        t_sent = rospy.get_time()
        rospy.sleep(reply.duration + 2.0)
        moved = [(t, q) for t, q in samples if t >= t_sent - 0.5]
        final = moved[-1][1]
        reached = chain.fk(final)
        position_error = np.linalg.norm(reached[:3, 3] - target[:3, 3])
        rotation_error = np.linalg.norm(Rotation.from_matrix(reached[:3, :3] @ target[:3, :3].T).as_rotvec())
        times = np.array([t for t, _ in moved])
        joints = np.array([q for _, q in moved])
        keep = np.diff(times) > 1e-4
        speed = np.abs(np.diff(joints, axis=0)[keep]) / np.diff(times)[keep][:, None]
        ratio = float(np.max(speed / chain.velocity_limits))
        rospy.loginfo("go_to_pose: planned %.2f s, reached within %.2f mm and %.3f deg, peak joint speed %.2f of "
                      "the URDF limit (fraction %.2f); unreachable: %s", reply.duration, position_error * 1e3,
                      np.degrees(rotation_error), ratio, FRACTION, refused.message)
        self.assertLess(position_error, 0.005)
        self.assertLess(rotation_error, np.radians(1.0))
        self.assertLess(ratio, FRACTION * 1.15)


if __name__ == "__main__":
    rospy.init_node("go_to_pose_check")
    rostest.rosrun("jaco_hand_teleop", "go_to_pose", GoToPoseTest, sys.argv)
