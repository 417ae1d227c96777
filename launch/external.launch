<launch>
  <!-- A camera driven by its own ROS driver (teleop.launch camera:=external): nothing is started for the images,
       and the driver's tf frames are left alone. The regulator needs tf from the robot base to the images' frame:
       with mount:=true the camera_mount node publishes base -> camera_link from config/camera_mount.yaml (set
       `frame` there to the driver's root frame, e.g. camera_link) and no optical frames (the driver has them).
       roslaunch launch/external.launch [mount:=true] -->
  <arg name="mount" default="false" doc="true: publish base -> camera_link (config/camera_mount.yaml)"/>
  <include file="$(dirname)/camera_mount.launch" if="$(arg mount)">
    <arg name="optical_frames" value="[]"/>
  </include>
</launch>
