<launch>
  <!-- A webcam (V4L2 through OpenCV) or a video file as /camera/rgb/image_raw + /camera/rgb/camera_info
       (config/webcam.yaml; the arguments, when given, override it).
       roslaunch launch/webcam.launch [device:=0|/dev/video2|clip.mp4] [loop:=true] [calibration_file:=ost.yaml]
       A played file ends the launch at its end unless loop:=true. Where the camera is mounted: config/camera_mount.yaml
       (static tf base -> camera_link -> camera_rgb_optical_frame; mount:=false when something else publishes it). -->
  <env name="OPENBLAS_NUM_THREADS" value="1"/>  <!-- more BLAS threads stall tiny solves on a busy machine (tools/env.sh) -->
  <arg name="device" default="" doc="camera index, /dev/videoN, or a video file path (default: config/webcam.yaml)"/>
  <arg name="loop" default="" doc="true: a video file starts over at its end"/>
  <arg name="calibration_file" default="" doc="camera_calibration YAML (default: config/webcam.yaml)"/>
  <arg name="mount" default="true" doc="publish the camera mount as tf (config/camera_mount.yaml)"/>
  <rosparam command="load" file="$(dirname)/../config/webcam.yaml"/>
  <node name="webcam" pkg="jaco_hand_teleop" type="webcam" output="screen">
    <param name="device" value="$(arg device)" type="str" if="$(eval device != '')"/>
    <param name="loop" value="$(arg loop)" type="bool" if="$(eval loop != '')"/>
    <param name="calibration_file" value="$(arg calibration_file)" if="$(eval calibration_file != '')"/>
  </node>
  <include file="$(dirname)/camera_mount.launch" if="$(arg mount)">
    <arg name="optical_frames" value="[camera_rgb_optical_frame]"/>
  </include>
</launch>
