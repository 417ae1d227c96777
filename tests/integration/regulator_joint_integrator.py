#!/usr/bin/env python3
"""Test-only stand-in for the hardware interface: integrates the regulator's joint velocity command into
/joint_states at 100 Hz, starting at Kinova's home pose; no command for 0.1 s -> zero velocity (watchdog)."""
import numpy as np
import rospy
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64, Float64MultiArray

JOINTS = [f"j2n6s300_joint_{i}" for i in range(1, 7)]
FINGERS = [f"j2n6s300_joint_finger_{i}" for i in range(1, 4)]
HOME = [4.8047, 2.9248, 1.0020, 4.2032, 1.4458, 1.3233]
FINGER_CLOSED = 1.3  # [rad] finger joint angle for gripper command 1


def main():
    rospy.init_node("regulator_joint_integrator")
    state = {"qdot": np.zeros(6), "stamp": -1.0, "grip": 0.0}
    q = np.array(HOME)

    def on_command(msg):
        if len(msg.data) == 6 and np.all(np.isfinite(msg.data)):
            state["qdot"], state["stamp"] = np.array(msg.data), rospy.get_time()

    def on_gripper(msg):
        state["grip"] = min(max(msg.data, 0.0), 1.0)

    rospy.Subscriber("/joint_group_velocity_controller/command", Float64MultiArray, on_command, queue_size=1)
    rospy.Subscriber("/gripper/command", Float64, on_gripper, queue_size=1)
    pub = rospy.Publisher("/joint_states", JointState, queue_size=1)
    rate, dt = rospy.Rate(100), 0.01
    while not rospy.is_shutdown():
        if rospy.get_time() - state["stamp"] > 0.1:
            state["qdot"] = np.zeros(6)
        q = q + state["qdot"] * dt
        msg = JointState(name=JOINTS + FINGERS, position=list(q) + [state["grip"] * FINGER_CLOSED] * 3)
        msg.header.stamp = rospy.Time.now()
        pub.publish(msg)
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            break


if __name__ == "__main__":
    main()
