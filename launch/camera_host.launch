<launch>
  <!-- The camera's computer of a two-host setup: the camera driver (with its mount tf) and the hand detector,
       publishing /hand for the regulator on the arm's computer (launch/arm_host.launch, which runs the master).
       source:=scripted_hand publishes a scripted hand instead (no camera; the two-host test uses it).
       roslaunch launch/camera_host.launch [camera:=kinect|realsense|synthetic_camera] [source:=camera|scripted_hand] -->
  <arg name="camera" default="kinect" doc="kinect | realsense | synthetic_camera"/>
  <arg name="source" default="camera" doc="camera (camera + hand detector) | scripted_hand (no camera)"/>
  <env name="OPENBLAS_NUM_THREADS" value="1"/>
  <group if="$(eval source == 'camera')">
    <include file="$(dirname)/$(arg camera).launch"/>
    <include file="$(dirname)/detector.launch"/>
  </group>
  <group if="$(eval source == 'scripted_hand')">
    <rosparam command="load" file="$(dirname)/../config/scripted_hand.yaml"/>
    <node name="scripted_hand" pkg="jaco_hand_teleop" type="scripted_hand" output="screen"/>
    <include file="$(dirname)/camera_mount.launch"/>  <!-- tf base -> the scripted palm's frame -->
  </group>
</launch>
