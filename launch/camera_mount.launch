<launch>
  <!-- Where the camera is, as static tf (config/camera_mount.yaml): base -> camera_link -> the optical frames.
       Included by the project's own camera launch files, each naming its optical frames.
       roslaunch launch/camera_mount.launch [optical_frames:="[camera_depth_optical_frame]"] -->
  <env name="OPENBLAS_NUM_THREADS" value="1"/>  <!-- more BLAS threads stall tiny solves on a busy machine (tools/env.sh) -->
  <arg name="optical_frames" default="[camera_depth_optical_frame]" doc="YAML list; [] = only base -> camera_link"/>
  <rosparam command="load" file="$(dirname)/../config/camera_mount.yaml"/>
  <rosparam param="camera_mount/optical_frames" subst_value="true">$(arg optical_frames)</rosparam>
  <node name="camera_mount" pkg="jaco_hand_teleop" type="camera_mount" output="screen"/>
</launch>
