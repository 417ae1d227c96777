<launch>
  <!-- Camera-mount calibration, run once: the camera, the hand detector, the arm and robot_state_publisher, no
       regulator; calibrate_camera_mount moves the tool to 7 poses and fits the camera pose to where the palm was
       seen there (config/calibrate_camera_mount.yaml), then writes config/camera_mount.yaml and ends the launch.
       roslaunch launch/calibrate_camera_mount.launch [camera:=kinect|realsense|external] [arm:=kinova|pybullet]
                      [depth:=... camera_info:=...] -->
  <env name="OPENBLAS_NUM_THREADS" value="1"/>  <!-- more BLAS threads stall tiny solves on a busy machine (tools/env.sh) -->
  <arg name="camera" default="kinect" doc="kinect | realsense | synthetic_camera | external"/>
  <arg name="arm" default="kinova" doc="kinova | pybullet"/>
  <arg name="variant" default="j2n6s300"/>
  <arg name="depth" default="/camera/depth/image_raw"/>
  <arg name="camera_info" default="/camera/depth/camera_info"/>
  <param name="robot_description" textfile="$(find jaco_description)/urdf/$(arg variant).urdf"/>
  <node name="robot_state_publisher" pkg="robot_state_publisher" type="robot_state_publisher"/>
  <include file="$(dirname)/hw_interface.launch">
    <arg name="type" value="$(arg arm)"/>
    <arg name="urdf" value="$(find jaco_description)/urdf/$(arg variant).urdf"/>
  </include>
  <include file="$(dirname)/$(arg camera).launch"/>
  <include file="$(dirname)/detector.launch">
    <arg name="depth" value="$(arg depth)"/>
    <arg name="camera_info" value="$(arg camera_info)"/>
  </include>
  <rosparam command="load" file="$(dirname)/../config/calibrate_camera_mount.yaml"/>
  <node name="calibrate_camera_mount" pkg="jaco_hand_teleop" type="calibrate_camera_mount" output="screen"
        required="true"/>
</launch>
