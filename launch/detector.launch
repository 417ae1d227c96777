<launch>
  <!-- The hand detector node with its parameters (config/detector.yaml).
       roslaunch launch/detector.launch [depth:=/camera/depth/image_raw] [camera_info:=/camera/depth/camera_info]
       Publishes /hand (jaco_hand_teleop/HandObservation) and /hand_detector/debug_image (rgb8).
       detector:=landmarks: the landmark detector on the colour image instead (config/landmark_detector.yaml,
       MediaPipe Hands), same /hand: roslaunch launch/detector.launch detector:=landmarks [rgb:=...]
       [rgb_camera_info:=...] [aligned_depth:=/camera/aligned_depth_to_color/image_raw] -->
  <env name="OPENBLAS_NUM_THREADS" value="1"/>  <!-- more BLAS threads stall tiny solves on a busy machine (tools/env.sh) -->
  <arg name="depth" default="/camera/depth/image_raw" doc="depth image topic (16UC1 [mm] or 32FC1 [m])"/>
  <arg name="camera_info" default="/camera/depth/camera_info"/>
  <arg name="rgb" default="/camera/rgb/image_raw" doc="RGB image topic (rgb8/bgr8), registered to depth if both"/>
  <arg name="detector" default="depth" doc="depth (depth images) | landmarks (hand landmarks on the RGB image) | in_camera (no node here: the synthetic camera detects)"/>
  <arg name="rgb_camera_info" default="/camera/rgb/camera_info" doc="landmarks: camera_info of the RGB image"/>
  <arg name="aligned_depth" default="" doc="landmarks: depth registered to the RGB image; empty: from the palm size"/>
  <rosparam command="load" file="$(dirname)/../config/detector.yaml" if="$(eval detector == 'depth')"/>
  <node name="hand_detector" pkg="jaco_hand_teleop" type="hand_detector" output="screen"
        if="$(eval detector == 'depth')">
    <remap from="/camera/depth/image_raw" to="$(arg depth)"/>
    <remap from="/camera/depth/camera_info" to="$(arg camera_info)"/>
    <remap from="/camera/rgb/image_raw" to="$(arg rgb)"/>
  </node>
  <group if="$(eval detector == 'landmarks')">
    <rosparam command="load" file="$(dirname)/../config/landmark_detector.yaml"/>
    <node name="landmark_detector" pkg="jaco_hand_teleop" type="landmark_detector" output="screen">
      <remap from="/camera/rgb/image_raw" to="$(arg rgb)"/>
      <remap from="/camera/rgb/camera_info" to="$(arg rgb_camera_info)"/>
      <remap from="/camera/depth/image_raw" to="$(arg aligned_depth)" if="$(eval aligned_depth != '')"/>
      <param name="depth_image" value="true" if="$(eval aligned_depth != '')"/>
    </node>
  </group>
</launch>
