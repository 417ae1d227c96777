<?xml version="1.0"?>
<package format="3">
  <name>jaco_hand_teleop</name>
  <version>0.1.0</version>
  <description>Bare-hand teleoperation of robot arms from a depth camera: hand detector, Kinect driver, synthetic camera, chain-Jacobian regulator and kinematics for any URDF arm.</description>
  <maintainer email="dev@jaco-hand-teleop.invalid">jaco_hand_teleop developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>rospy</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>trajectory_msgs</depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>jaco_description</exec_depend>
</package>
