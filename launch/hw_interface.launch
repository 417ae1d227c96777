<launch>
  <!-- The hardware interface (config/hw_interface.yaml): the PyBullet simulation by default, the real Jaco with
       type:=kinova. roslaunch launch/hw_interface.launch [type:=kinova] [gui:=true] [sim_time:=true]
       Publishes /joint_states, /diagnostics (and /clock with sim_time); takes
       /joint_group_velocity_controller/command, /joint_trajectory, /gripper/command; services /hw_interface/*.
       The arm driver is the only required node of the shipped launches: when a client (camera, detector,
       regulator) dies, hw_interface stays up, its watchdog stops the arm and it waits for the next command; when
       hw_interface itself dies the launch ends, as nothing can move the arm any more. -->
  <env name="OPENBLAS_NUM_THREADS" value="1"/>  <!-- more BLAS threads stall tiny solves on a busy machine (tools/env.sh) -->
  <arg name="type" default="pybullet" doc="backend: pybullet | kinova | kinova_ros (a running kinova-ros driver)"/>
  <arg name="gui" default="false" doc="PyBullet window (needs a display)"/>
  <arg name="sim_time" default="false" doc="the loop publishes /clock and sets /use_sim_time"/>
  <arg name="real_time_factor" default="1.0" doc="with sim_time: simulated seconds per wall second"/>
  <arg name="urdf" default="$(dirname)/../src/jaco_description/urdf/j2n6s300.urdf"/>
  <param if="$(arg sim_time)" name="use_sim_time" value="true"/>
  <rosparam command="load" file="$(dirname)/../config/hw_interface.yaml"/>
  <node pkg="jaco_hw_interface" type="hw_interface" name="hw_interface" output="screen" required="true">
    <param name="type" value="$(arg type)"/>
    <param name="urdf_path" value="$(arg urdf)"/>
    <param name="publish_clock" value="$(arg sim_time)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="pybullet/gui" value="$(arg gui)"/>
  </node>
</launch>
