#!/usr/bin/env python3
"""rostest node: with the scripted hand and a joint integrator or the simulation, the tool follows the hand:
tool displacement vs. the palm displacement mapped by hand-derived default camera axes and the 0.5 scale."""
import sys
import unittest

import numpy as np
import rospy
import rostest
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64

from jaco_description.model_paths import BASE_LINK, TIP_LINK, urdf_path
from jaco_hand_teleop.kinematic_chain import KinematicChain
from jaco_hand_teleop.msg import HandObservation, TeleopStatus

# Default camera pose, written out by hand: optical x -> -y_base, optical y -> -z_base, optical z -> +x_base.
OPTICAL_TO_BASE = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
SCALE = 0.5


class RegulatorFollowsHand(unittest.TestCase):
    def test_tool_follows_hand(self):
        chain = KinematicChain.from_urdf_file(urdf_path("j2n6s300"), BASE_LINK, TIP_LINK)
        log = {"tool": [], "palm": [], "status": [], "gripper": []}

        def on_joints(msg):
            pos = dict(zip(msg.name, msg.position))
            if all(n in pos for n in chain.joint_names):
                log["tool"].append((rospy.get_time(), chain.fk([pos[n] for n in chain.joint_names])[:3, 3]))

        def on_hand(msg):
            if msg.present:
                p = msg.palm.position
                log["palm"].append((msg.header.stamp.to_sec(), np.array([p.x, p.y, p.z])))

        rospy.Subscriber("/joint_states", JointState, on_joints, queue_size=10)
        rospy.Subscriber("/hand", HandObservation, on_hand, queue_size=10)
        rospy.Subscriber("/regulator/status", TeleopStatus,
                         lambda m: log["status"].append((rospy.get_time(), m.state)), queue_size=10)
        rospy.Subscriber("/gripper/command", Float64, lambda m: log["gripper"].append(m.data), queue_size=10)
        duration = float(rospy.get_param("~duration", 10.0))
        start = rospy.get_time()
        while not rospy.is_shutdown() and rospy.get_time() - start < duration:
            rospy.sleep(0.1)

        engaged = [t for t, s in log["status"] if s == TeleopStatus.TRACKING]
        self.assertTrue(engaged, "the regulator never reached tracking")
        t_engage = engaged[0]
        palm_t = np.array([t for t, _ in log["palm"]])
        palm = np.array([p for _, p in log["palm"]])
        palm0 = palm[np.searchsorted(palm_t, t_engage) - 1]
        tool_t = np.array([t for t, _ in log["tool"]])
        tool = np.array([p for _, p in log["tool"]])
        tool0 = tool[np.searchsorted(tool_t, t_engage)]
        moves_end = t_engage + float(rospy.get_param("~moves_time", 6.0))
        window = (tool_t > t_engage) & (tool_t < moves_end)
        actual = tool[window]

        def expected(delay):
            """Tool positions the palm asked for ``delay`` [s] earlier."""
            idx = np.clip(np.searchsorted(palm_t, tool_t[window] - delay) - 1, 0, len(palm) - 1)
            return tool0 + SCALE * (palm[idx] - palm0) @ OPTICAL_TO_BASE.T

        delays = np.arange(0.0, 0.8, 0.02)
        errors = [np.linalg.norm(actual - expected(d), axis=1) for d in delays]
        best = int(np.argmin([np.median(e) for e in errors]))
        error = errors[best]
        reach = np.max(np.abs(actual - tool0), axis=0)
        rospy.loginfo("tool follows hand: %d samples, lag %.2f s, error median %.1f mm, max %.1f mm "
                      "(no lag allowed: median %.1f mm); reach per axis %s mm", len(error), delays[best],
                      1e3 * np.median(error), 1e3 * np.max(error), 1e3 * np.median(errors[0]),
                      np.round(1e3 * reach, 1))
        self.assertGreater(len(error), 200)
        self.assertTrue(np.all(reach > 0.04), f"tool reach per axis {reach} m, expected ~0.05 m on each")
        self.assertLess(delays[best], 0.5)
        self.assertLess(np.median(error), 0.005)
        self.assertLess(np.max(error), 0.015)
        self.assertIn(1.0, log["gripper"], "the fist never closed the gripper")


if __name__ == "__main__":
    rospy.init_node("regulator_follows_hand_check")
    rostest.rosrun("jaco_hand_teleop", "regulator_follows_hand", RegulatorFollowsHand, sys.argv)
