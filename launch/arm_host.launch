<launch>
  <!-- The arm's computer of a two-host setup (the thesis ran the camera and the arm on separate machines): the arm
       model, robot_state_publisher, the hardware interface and the regulator. The camera's computer runs
       launch/camera_host.launch. Both need ROS_MASTER_URI pointing at this computer's master and ROS_IP set to
       their own address on the network between them (docs/multi_host.md).
       roslaunch launch/arm_host.launch [arm:=kinova|pybullet] [variant:=j2n6s300|jaco_v1] [mode:=tracking|joystick] -->
  <arg name="arm" default="kinova" doc="kinova (the Jaco on USB) | pybullet (simulation)"/>
  <arg name="variant" default="j2n6s300" doc="j2n6s300 (Jaco2) | jaco_v1"/>
  <arg name="mode" default="tracking" doc="tracking (tool follows the palm) | joystick"/>
  <env name="OPENBLAS_NUM_THREADS" value="1"/>
  <param name="robot_description" textfile="$(find jaco_description)/urdf/$(arg variant).urdf"/>
  <node name="robot_state_publisher" pkg="robot_state_publisher" type="robot_state_publisher"/>
  <include file="$(dirname)/hw_interface.launch">
    <arg name="type" value="$(arg arm)"/>
    <arg name="urdf" value="$(find jaco_description)/urdf/$(arg variant).urdf"/>
  </include>
  <include file="$(dirname)/regulator.launch">
    <arg name="mode" value="$(arg mode)"/>
  </include>
  <param name="regulator/urdf" value="robot_description"/>
</launch>
