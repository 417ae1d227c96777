<?xml version="1.0"?>
<package format="3">
  <name>jaco_description</name>
  <version>0.1.0</version>
  <description>URDF models of the Kinova Jaco2 (j2n6s300) and Jaco v1 6-DOF 3-finger arms, built from Kinova's DH parameters, and their rviz display.</description>
  <maintainer email="dev@jaco-hand-teleop.invalid">jaco_hand_teleop developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
</package>
