<launch>
  <!-- The synthetic Kinect (config/synthetic_camera.yaml): depth, RGB, camera_info and hand truth at 30 Hz,
       and where it is mounted as tf (config/camera_mount.yaml).
       roslaunch launch/synthetic_camera.launch [mode:=routine|random] [detect_in_process:=true]
       detect_in_process: the node also detects the hand (config/detector.yaml) and publishes /hand itself; start
       no hand_detector node then (teleop.launch detector:=in_camera does that). -->
  <arg name="mode" default="routine"/>
  <arg name="detect_in_process" default="false" doc="the camera node runs the hand detector and publishes /hand"/>
  <env name="OPENBLAS_NUM_THREADS" value="1"/>
  <rosparam command="load" file="$(dirname)/../config/synthetic_camera.yaml"/>
  <node name="synthetic_camera" pkg="jaco_hand_teleop" type="synthetic_camera" output="screen">
    <param name="mode" value="$(arg mode)"/>
    <param name="detect_in_process" value="$(arg detect_in_process)"/>
    <rosparam command="load" file="$(dirname)/../config/detector.yaml" if="$(arg detect_in_process)"/>
  </node>
  <include file="$(dirname)/camera_mount.launch">
    <arg name="optical_frames" value="[camera_depth_optical_frame]"/>
  </include>
</launch>
