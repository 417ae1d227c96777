<launch>
  <!-- The synthetic Kinect (config/synthetic_camera.yaml): depth, RGB, camera_info and hand truth at 30 Hz.
       roslaunch launch/synthetic_camera.launch [mode:=routine|random] -->
  <arg name="mode" default="routine"/>
  <rosparam command="load" file="$(dirname)/../config/synthetic_camera.yaml"/>
  <node name="synthetic_camera" pkg="jaco_hand_teleop" type="synthetic_camera" output="screen" required="true">
    <param name="mode" value="$(arg mode)"/>
  </node>
</launch>
