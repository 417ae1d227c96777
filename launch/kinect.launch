<launch>
  <!-- A Kinect v1 as /camera/depth/* and /camera/rgb/* (config/kinect.yaml), mounted as config/camera_mount.yaml
       says (tf base -> camera_link -> camera_depth_optical_frame; the node adds the RGB frame). Without a Kinect:
       FAKENECT_PATH=<dump dir> roslaunch launch/kinect.launch plays a fakenect dump back. -->
  <env name="OPENBLAS_NUM_THREADS" value="1"/>  <!-- more BLAS threads stall tiny solves on a busy machine (tools/env.sh) -->
  <rosparam command="load" file="$(dirname)/../config/kinect.yaml"/>
  <node name="kinect" pkg="jaco_hand_teleop" type="kinect" output="screen"/>
  <include file="$(dirname)/camera_mount.launch">
    <arg name="optical_frames" value="[camera_depth_optical_frame]"/>
  </include>
</launch>
