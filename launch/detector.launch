<launch>
  <!-- The hand detector node with its parameters (config/detector.yaml).
       roslaunch launch/detector.launch [depth:=/camera/depth/image_raw] [camera_info:=/camera/depth/camera_info]
       Publishes /hand (jaco_hand_teleop/HandObservation) and /hand_detector/debug_image (rgb8). -->
  <arg name="depth" default="/camera/depth/image_raw" doc="depth image topic (16UC1 [mm] or 32FC1 [m])"/>
  <arg name="camera_info" default="/camera/depth/camera_info"/>
  <arg name="rgb" default="/camera/rgb/image_raw" doc="RGB image topic (rgb8/bgr8), registered to depth if both"/>
  <rosparam command="load" file="$(dirname)/../config/detector.yaml"/>
  <node name="hand_detector" pkg="jaco_hand_teleop" type="hand_detector" output="screen" required="true">
    <remap from="/camera/depth/image_raw" to="$(arg depth)"/>
    <remap from="/camera/depth/camera_info" to="$(arg camera_info)"/>
    <remap from="/camera/rgb/image_raw" to="$(arg rgb)"/>
  </node>
</launch>
