#!/usr/bin/env python3
"""Stand-in for a detector that sees the gripper: publishes /hand at 30 Hz at the tool's position (forward
kinematics of /joint_states) as a camera at a known place would see it, ~true_xyz / ~true_rpy being that
camera's camera_link in the base frame ([m], [rad]), with ~noise [m] per axis, in camera_depth_optical_frame."""
import numpy as np
import rospy
from sensor_msgs.msg import JointState

from jaco_description.model_paths import BASE_LINK, TIP_LINK
from jaco_hand_teleop.camera.camera_mount import OPTICAL_IN_BODY, pose_from_xyz_rpy
from jaco_hand_teleop.hand_msg_conversion import to_msg
from jaco_hand_teleop.hand_observation import HandObservation
from jaco_hand_teleop.kinematic_chain import KinematicChain
from jaco_hand_teleop.msg import HandObservation as HandObservationMsg

if __name__ == "__main__":
    rospy.init_node("tool_as_hand")
    chain = KinematicChain.from_urdf_string(rospy.get_param("/robot_description"), BASE_LINK, TIP_LINK)
    optical = pose_from_xyz_rpy(rospy.get_param("~true_xyz"), rospy.get_param("~true_rpy")) @ OPTICAL_IN_BODY
    base_to_optical = np.linalg.inv(optical)
    noise, rng, joints = rospy.get_param("~noise", 0.002), np.random.default_rng(0), {}
    rospy.Subscriber("/joint_states", JointState, lambda m: joints.update(zip(m.name, m.position)), queue_size=5)
    pub = rospy.Publisher("/hand", HandObservationMsg, queue_size=5)
    rate = rospy.Rate(30.0)
    while not rospy.is_shutdown():
        if all(n in joints for n in chain.joint_names):
            tool = chain.fk([joints[n] for n in chain.joint_names])[:3, 3]
            seen = (base_to_optical @ np.append(tool, 1.0))[:3] + rng.normal(0.0, noise, 3)
            obs = HandObservation(stamp=rospy.get_time(), present=True, position=seen, confidence=1.0,
                                  open_confidence=1.0)
            pub.publish(to_msg(obs, "camera_depth_optical_frame"))
        rate.sleep()
