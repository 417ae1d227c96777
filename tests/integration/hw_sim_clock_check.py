#!/usr/bin/env python3
"""rostest node for hw_sim_clock.test: simulated time advances at the configured factor of wall time, and joint 1
moves by the commanded speed times the simulated time it was commanded for."""
import sys
import time
import unittest

import rospy
import rostest
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray

JOINT = "j2n6s300_joint_1"
SPEED = 0.2  # [rad/s]


class HwSimClock(unittest.TestCase):
    def test_clock_and_motion_in_simulated_time(self):
        positions = {}
        rospy.Subscriber("/joint_states", JointState,
                         lambda m: positions.update(last=(m.header.stamp.to_sec(), m.position[m.name.index(JOINT)])))
        pub = rospy.Publisher("/joint_group_velocity_controller/command", Float64MultiArray, queue_size=1)
        wall_deadline = time.monotonic() + 30.0
        while "last" not in positions or pub.get_num_connections() == 0:
            self.assertLess(time.monotonic(), wall_deadline, "no /joint_states within 30 s")
            time.sleep(0.05)
        sim0, wall0 = rospy.get_time(), time.monotonic()
        time.sleep(1.0)
        factor = (rospy.get_time() - sim0) / (time.monotonic() - wall0)
        # at most the configured factor; less when a loaded machine makes cycles late (simulated time then waits)
        self.assertGreater(factor, 1.0)
        self.assertLess(factor, rospy.get_param("~real_time_factor") * 1.1)

        start_stamp, start_q = positions["last"]
        rate = rospy.Rate(100)  # in simulated time
        while rospy.get_time() < start_stamp + 2.0:
            pub.publish(Float64MultiArray(data=[SPEED, 0, 0, 0, 0, 0]))
            rate.sleep()
        rospy.sleep(0.5)  # the watchdog stops the arm
        end_stamp, end_q = positions["last"]
        moved = end_q - start_q
        print(f"[hw_sim_clock] real-time factor {factor:.2f}; joint 1 moved {moved:.4f} rad in 2 s simulated")
        self.assertAlmostEqual(moved, SPEED * 2.0, delta=0.03)


if __name__ == "__main__":
    rospy.init_node("hw_sim_clock_check")
    rostest.rosrun("jaco_teleop_tests", "hw_sim_clock", HwSimClock, sys.argv)
