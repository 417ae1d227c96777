<launch>
  <!-- An Intel RealSense (D4xx, SR30x, L515) as /camera/depth/* (aligned to colour, 16UC1 [mm]) and /camera/rgb/*
       (config/realsense.yaml), mounted as config/camera_mount.yaml says (tf base -> camera_link ->
       camera_color_optical_frame). Without a camera: roslaunch launch/realsense.launch bag:=recording.bag -->
  <env name="OPENBLAS_NUM_THREADS" value="1"/>  <!-- more BLAS threads stall tiny solves on a busy machine (tools/env.sh) -->
  <arg name="bag" default="" doc="recording to play (.bag / .db3); empty: the live camera"/>
  <rosparam command="load" file="$(dirname)/../config/realsense.yaml"/>
  <node name="realsense" pkg="jaco_hand_teleop" type="realsense" output="screen">
    <param name="bag" value="$(arg bag)"/>
  </node>
  <include file="$(dirname)/camera_mount.launch">
    <arg name="optical_frames" value="[camera_color_optical_frame]"/>
  </include>
</launch>
