<launch>
  <!-- The `make demo` session, headless: launch/teleop.launch with the synthetic Kinect and the PyBullet Jaco on
       simulated time, the session's overrides (config/demo.yaml) and session_report, which prints what happened
       and ends the launch.
       roslaunch launch/demo.launch [mode:=tracking|joystick] [real_time_factor:=0.5] [gui:=true] [rviz:=true] -->
  <env name="OPENBLAS_NUM_THREADS" value="1"/>  <!-- more BLAS threads stall tiny solves on a busy machine (tools/env.sh) -->
  <arg name="variant" default="j2n6s300"/>
  <arg name="mode" default="tracking"/>
  <arg name="detector" default="in_camera" doc="in_camera: the synthetic camera node detects the hand itself (no image serialisation: image -> command 65 vs 176 ms median, bench_latency); depth: the hand_detector node"/>
  <arg name="gui" default="false" doc="PyBullet window (needs a display)"/>
  <arg name="rviz" default="false" doc="rviz with the arm, the palm/target/tool markers and the cube (needs a display)"/>
  <arg name="real_time_factor" default="1.0" doc="simulated seconds per wall second: 1.0 is real time; 0.5 gives the synthetic camera and the detector more of a busy machine"/>
  <arg name="duration" default="32.0" doc="[s] simulated length of the session (the routine takes ~30 s)"/>
  <arg name="report" default="$(dirname)/../out/demo_report.json"/>
  <arg name="session_report" default="true" doc="false: no report node (the launch then runs until stopped)"/>
  <include file="$(dirname)/teleop.launch">
    <arg name="camera" value="synthetic_camera"/>
    <arg name="arm" value="pybullet"/>
    <arg name="variant" value="$(arg variant)"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="detector" value="$(arg detector)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="gui" value="$(arg gui)"/>
    <arg name="sim_time" value="true"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
  </include>
  <rosparam command="load" file="$(dirname)/../config/demo.yaml"/>
  <node name="session_report" pkg="jaco_hand_teleop" type="session_report" required="true" output="screen"
        if="$(arg session_report)">
    <param name="duration" value="$(arg duration)"/>
    <param name="report" value="$(arg report)"/>
    <!-- the scripted routine's pick is laid out for tracking; in joystick mode the report does not require it -->
    <param name="require_pick" value="$(eval mode == 'tracking')"/>
  </node>
</launch>
