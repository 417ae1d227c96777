<launch>
  <!-- The `make demo` session, headless. Grows with the stack: model + tf now; later the simulated arm,
       regulator, detector and synthetic camera. session_report ends the launch when the session is over. -->
  <arg name="variant" default="j2n6s300"/>
  <arg name="duration" default="5.0" doc="[s] length of the session"/>
  <arg name="report" default="$(dirname)/../out/demo_report.json"/>
  <include file="$(find jaco_description)/launch/display.launch">
    <arg name="variant" value="$(arg variant)"/>
    <arg name="rviz" value="false"/>
  </include>
  <node name="session_report" pkg="jaco_hand_teleop" type="session_report" required="true" output="screen">
    <param name="duration" value="$(arg duration)"/>
    <param name="report" value="$(arg report)"/>
  </node>
</launch>
