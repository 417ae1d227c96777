#!/usr/bin/env python3
"""A stand-in for someone else's camera driver's tf: publishes the static transforms in ~transforms, each
[parent, child, x, y, z, roll, pitch, yaw] ([m], fixed-axis [rad])."""
import rospy
import tf2_ros

from jaco_hand_teleop.camera.camera_mount import pose_from_xyz_rpy
from jaco_hand_teleop.ros_transforms import transform_msg

if __name__ == "__main__":
    rospy.init_node("static_frames", disable_rostime=True)  # no /clock subscription: static tf needs none
    stamp = rospy.Time.now()
    broadcaster = tf2_ros.StaticTransformBroadcaster()
    broadcaster.sendTransform([transform_msg(parent, child, pose_from_xyz_rpy(values[:3], values[3:]), stamp)
                               for parent, child, *values in rospy.get_param("~transforms")])
    rospy.spin()
