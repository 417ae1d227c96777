#!/usr/bin/env python3
"""rostest node for demo_chain.test: the hand goes camera -> detector -> regulator -> simulated arm."""
import sys
import unittest

import numpy as np
import rospy
import rostest
from sensor_msgs.msg import JointState

from jaco_description.model_paths import BASE_LINK, TIP_LINK
from jaco_hand_teleop.kinematic_chain import KinematicChain
from jaco_hand_teleop.msg import HandObservation, TeleopStatus


class DemoChain(unittest.TestCase):
    def test_hand_reaches_the_arm(self):
        until = rospy.get_param("~until")
        chain = KinematicChain.from_urdf_string(rospy.get_param("/robot_description"), BASE_LINK, TIP_LINK)
        amplitude = rospy.get_param("/synthetic_camera/routine/amplitude")
        scale = rospy.get_param("/regulator/motion_scale")
        # where the palm's first move (optical +x, the user's right) takes the tool in the base frame (by hand
        # from the camera's tf: the default mount faces +x_base, so optical x = -y_base)
        axis = np.asarray(rospy.get_param("~first_move_axis", [0.0, -1.0, 0.0]), float)
        truth, hands, tool, states = {}, {}, [], []

        def palm(msg):
            p = msg.palm.position
            return np.array([p.x, p.y, p.z])

        def on_joints(msg):
            q = dict(zip(msg.name, msg.position))
            if all(n in q for n in chain.joint_names):
                tool.append((rospy.get_time(), chain.fk([q[n] for n in chain.joint_names])[:3, 3]))

        rospy.Subscriber("/camera/hand_truth", HandObservation,
                         lambda m: truth.__setitem__(m.header.stamp.to_nsec(), m), queue_size=30)
        rospy.Subscriber("/hand", HandObservation, lambda m: hands.__setitem__(m.header.stamp.to_nsec(), m),
                         queue_size=30)
        rospy.Subscriber("/regulator/status", TeleopStatus,
                         lambda m: states.append((rospy.get_time(), m.state_name)), queue_size=30)
        rospy.Subscriber("/joint_states", JointState, on_joints, queue_size=100)
        while not rospy.is_shutdown() and rospy.get_time() < until:
            rospy.sleep(0.1)

        shown = [s for s, m in truth.items() if m.present]
        self.assertGreater(len(shown), 60, "the synthetic camera showed too few hand frames")
        found = [s for s in shown if s in hands and hands[s].present]
        self.assertGreater(len(found), 0.9 * len(shown), f"detector found {len(found)}/{len(shown)} hands")
        errors = [np.linalg.norm(palm(hands[s]) - palm(truth[s])) for s in found]
        self.assertLess(np.median(errors), 0.025, "detected palm too far from the truth")
        self.assertFalse(any(hands[s].present for s, m in truth.items() if not m.present and s in hands),
                         "a hand was reported in a frame without one")

        engaged = [t for t, s in states if s == "tracking"]
        self.assertTrue(engaged, f"the regulator never tracked; states: {sorted(set(s for _, s in states))}")
        t_engage = engaged[0]
        start = next(p for t, p in tool if t >= t_engage)
        moved = np.array([p - start for t, p in tool if t >= t_engage])
        # palm +x (optical, the user's right) by `amplitude` out and back: tool along `axis` by scale x amplitude
        expected = scale * amplitude
        along = moved @ axis
        self.assertAlmostEqual(along.max(), expected, delta=0.35 * expected)
        # off that axis only the detector's noise (palm error p90 ~15 mm, x 0.5) moves the tool: a wrong axis
        # mapping would put the whole excursion there
        off_axis = np.linalg.norm(moved - np.outer(along, axis), axis=1)
        rospy.loginfo("demo_chain: %d/%d hands found, palm error median %.1f mm; tool peak along %s %.1f mm "
                      "(expected %.1f), off-axis p90 %.1f mm, max %.1f mm", len(found), len(shown),
                      1e3 * np.median(errors), axis.tolist(), 1e3 * along.max(), 1e3 * expected,
                      1e3 * np.percentile(off_axis, 90), 1e3 * off_axis.max())
        self.assertLess(np.percentile(off_axis, 90), 0.5 * expected, "the tool strayed off the expected axis")


if __name__ == "__main__":
    rospy.init_node("demo_chain_check")
    rostest.rosrun("jaco_teleop_tests", "demo_chain", DemoChain, sys.argv)
