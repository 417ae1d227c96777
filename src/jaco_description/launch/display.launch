<launch>
  <!-- Show the Jaco model in rviz: robot_state_publisher + a joint state source (Kinova's home pose).
       roslaunch jaco_description display.launch [variant:=j2n6s300|jaco_v1|thesis] [rviz:=false] -->
  <arg name="variant" default="j2n6s300"/>
  <arg name="rviz" default="true"/>
  <arg name="joint_states" default="true" doc="publish the home pose; false when another node publishes /joint_states"/>
  <param name="robot_description" textfile="$(find jaco_description)/urdf/$(arg variant).urdf"/>
  <node name="joint_state_publisher" pkg="joint_state_publisher" type="joint_state_publisher" if="$(arg joint_states)">
    <rosparam param="zeros">
      j2n6s300_joint_1: 4.8047
      j2n6s300_joint_2: 2.9248
      j2n6s300_joint_3: 1.0020
      j2n6s300_joint_4: 4.2032
      j2n6s300_joint_5: 1.4458
      j2n6s300_joint_6: 1.3233
    </rosparam>
    <param name="rate" value="30"/>
  </node>
  <node name="robot_state_publisher" pkg="robot_state_publisher" type="robot_state_publisher"/>
  <node name="rviz" pkg="rviz" type="rviz" args="-d $(find jaco_description)/rviz/jaco.rviz" if="$(arg rviz)"/>
</launch>
