<launch>
  <!-- A Kinect v1 as /camera/depth/* and /camera/rgb/* (config/kinect.yaml). Without a Kinect:
       FAKENECT_PATH=<dump dir> roslaunch launch/kinect.launch plays a fakenect dump back. -->
  <rosparam command="load" file="$(dirname)/../config/kinect.yaml"/>
  <node name="kinect" pkg="jaco_hand_teleop" type="kinect" output="screen" required="true"/>
</launch>
