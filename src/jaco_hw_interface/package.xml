<?xml version="1.0"?>
<package format="3">
  <name>jaco_hw_interface</name>
  <version>0.1.0</version>
  <description>ros_control-style hardware interface for arms: one read/write contract, a PyBullet simulation backend and the Kinova Jaco USB backend.</description>
  <maintainer email="dev@jaco-hand-teleop.invalid">jaco_hand_teleop developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rospy</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>sensor_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <exec_depend>python3-usb</exec_depend>
  <exec_depend>jaco_description</exec_depend>
  <exec_depend>jaco_hand_teleop</exec_depend>
</package>
