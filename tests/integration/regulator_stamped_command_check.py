#!/usr/bin/env python3
"""rostest node: /regulator/joint_command is the velocity command, named by the arm's joints, stamped with the
image stamp of a /hand that arrived before it (zero only before the first /hand), and the command stream stays
at the regulator's rate_hz although the regulator also steps on each /hand arrival (30 Hz)."""
import sys
import threading
import unittest

import numpy as np
import rospy
import rostest
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray

from jaco_description.model_paths import BASE_LINK, TIP_LINK, urdf_path
from jaco_hand_teleop.kinematic_chain import KinematicChain
from jaco_hand_teleop.msg import HandObservation


class RegulatorStampedCommand(unittest.TestCase):
    def test_stamped_command(self):
        chain = KinematicChain.from_urdf_file(urdf_path("j2n6s300"), BASE_LINK, TIP_LINK)
        lock = threading.Lock()
        commands, stamped, hand_stamps = [], [], set()

        def on_hand(msg):
            with lock:
                hand_stamps.add(msg.header.stamp.to_nsec())

        def on_stamped(msg):
            with lock:   # (stamp, whether that /hand had arrived here by now, names, velocity)
                stamp = msg.header.stamp.to_nsec()
                stamped.append((stamp, stamp in hand_stamps, tuple(msg.name), tuple(msg.velocity)))

        def on_command(msg):
            with lock:
                commands.append((rospy.get_time(), tuple(msg.data)))

        rospy.Subscriber("/hand", HandObservation, on_hand, queue_size=100, tcp_nodelay=True)
        rospy.Subscriber("/regulator/joint_command", JointState, on_stamped, queue_size=1000)
        rospy.Subscriber("/joint_group_velocity_controller/command", Float64MultiArray, on_command, queue_size=1000)
        while not rospy.is_shutdown() and not hand_stamps:
            rospy.sleep(0.05)
        rospy.sleep(0.5)   # the first commands after the first /hand
        with lock:
            commands.clear()
            stamped.clear()
            hands_before = len(hand_stamps)
        duration = float(rospy.get_param("~duration", 6.0))
        rospy.sleep(duration)
        with lock:
            commands, stamped, hands = list(commands), list(stamped), len(hand_stamps) - hands_before
        rate = (len(commands) - 1) / (commands[-1][0] - commands[0][0])
        moving = sum(1 for _, v in commands if np.any(np.abs(v) > 1e-6))
        rospy.loginfo(f"stamped command: {len(commands)} commands at {rate:.1f} Hz ({moving} nonzero), "
                      f"{len(stamped)} stamped, {hands} /hand in {duration:g} s")
        self.assertGreater(hands, 0.5 * 30.0 * duration, "the scripted hand did not arrive at ~30 Hz")
        self.assertLessEqual(rate, 105.0, "stepping on /hand arrivals must not add commands beyond rate_hz (100)")
        self.assertGreater(rate, 50.0)
        self.assertGreater(moving, 20, "the arm was never commanded to move: the check would be vacuous")
        self.assertTrue(all(names == tuple(chain.joint_names) for _, _, names, _ in stamped))
        self.assertTrue(all(stamp > 0 and arrived for stamp, arrived, _, _ in stamped),
                        "a stamped command carries a stamp of no /hand that arrived before it")
        self.assertGreater(len({stamp for stamp, _, _, _ in stamped}), 0.5 * hands, "stamps do not follow /hand")
        velocities = [v for _, _, _, v in stamped]
        sent = [v for _, v in commands]
        overlap = min(len(velocities), len(sent)) - 2   # the two streams start and end a message apart at most
        matched = sum(1 for v in velocities if v in set(sent))
        self.assertGreaterEqual(matched, overlap, "stamped velocities are not the commands sent")


if __name__ == "__main__":
    rospy.init_node("regulator_stamped_command_check")
    rostest.rosrun("jaco_hand_teleop", "regulator_stamped_command", RegulatorStampedCommand, sys.argv)
