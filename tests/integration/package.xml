<?xml version="1.0"?>
<package format="3">
  <name>jaco_teleop_tests</name>
  <version>0.1.0</version>
  <description>rostest integration tests of the workspace (on ROS_PACKAGE_PATH through tools/env.sh; not built).</description>
  <maintainer email="dev@jaco-hand-teleop.invalid">jaco_hand_teleop developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>rostest</exec_depend>
  <exec_depend>jaco_hand_teleop</exec_depend>
  <exec_depend>jaco_hw_interface</exec_depend>
  <exec_depend>jaco_description</exec_depend>
</package>
