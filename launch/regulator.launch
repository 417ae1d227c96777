<launch>
  <!-- The regulator node with its parameters (config/regulator.yaml); optionally the scripted hand as input.
       roslaunch launch/regulator.launch [scripted_hand:=true] [mode:=tracking|joystick] -->
  <env name="OPENBLAS_NUM_THREADS" value="1"/>  <!-- more BLAS threads stall tiny solves on a busy machine (tools/env.sh) -->
  <arg name="scripted_hand" default="false" doc="publish a scripted hand on /hand (no detector needed)"/>
  <arg name="mode" default="tracking"/>
  <rosparam command="load" file="$(dirname)/../config/regulator.yaml"/>
  <node name="regulator" pkg="jaco_hand_teleop" type="regulator" output="screen">
    <param name="mode" value="$(arg mode)"/>
  </node>
  <group if="$(arg scripted_hand)">
    <rosparam command="load" file="$(dirname)/../config/scripted_hand.yaml"/>
    <node name="scripted_hand" pkg="jaco_hand_teleop" type="scripted_hand" output="screen"/>
    <include file="$(dirname)/camera_mount.launch"/>  <!-- tf base -> the scripted palm's frame -->
  </group>
</launch>
