<launch>
  <!-- The synthetic Kinect (config/synthetic_camera.yaml): depth, RGB, camera_info and hand truth at 30 Hz,
       and where it is mounted as tf (config/camera_mount.yaml).
       roslaunch launch/synthetic_camera.launch [mode:=routine|random] -->
  <arg name="mode" default="routine"/>
  <rosparam command="load" file="$(dirname)/../config/synthetic_camera.yaml"/>
  <node name="synthetic_camera" pkg="jaco_hand_teleop" type="synthetic_camera" output="screen">
    <param name="mode" value="$(arg mode)"/>
  </node>
  <include file="$(dirname)/camera_mount.launch">
    <arg name="optical_frames" value="[camera_depth_optical_frame]"/>
  </include>
</launch>
