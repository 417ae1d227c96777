<launch>
  <!-- Hand teleoperation on real hardware: Kinect v1 -> hand detector -> regulator -> the Jaco over Kinova's SDK,
       with robot_state_publisher for tf. Either end can be its simulation instead:
       roslaunch launch/teleop.launch [camera:=kinect|realsense|synthetic_camera|external] [arm:=kinova|pybullet]
                                      [variant:=j2n6s300|jaco_v1] [mode:=tracking|joystick] [rviz:=true]
       Any other ROS camera: camera:=external depth:=/its/depth camera_info:=/its/camera_info [rgb:=/its/rgb]; its
       driver's tf is used as it is. The regulator looks the camera up in tf (robot base -> the images' frame):
       for the project's cameras (and external with mount:=true) config/camera_mount.yaml says where camera_link is;
       measure it or run calibrate_camera_mount once. The arm moves only while an engaged hand is tracked;
       it stops when the hand is lost, on /hw_interface/hold, and when a node dies (the hw_interface watchdog). -->
  <env name="OPENBLAS_NUM_THREADS" value="1"/>  <!-- more BLAS threads stall tiny solves on a busy machine (tools/env.sh) -->
  <arg name="camera" default="kinect"
       doc="kinect (libfreenect) | realsense (pyrealsense2) | synthetic_camera (the synthetic person) | external"/>
  <arg name="depth" default="/camera/depth/image_raw" doc="depth topic (16UC1 [mm] or 32FC1 [m])"/>
  <arg name="camera_info" default="/camera/depth/camera_info" doc="the depth image's CameraInfo topic"/>
  <arg name="rgb" default="/camera/rgb/image_raw" doc="RGB topic (registered to depth when both are used)"/>
  <arg name="detector" default="depth" doc="depth | landmarks (MediaPipe hand landmarks on the RGB image, e.g. camera:=webcam) | in_camera (camera:=synthetic_camera only: the camera node runs the depth detector itself)"/>
  <arg name="rgb_camera_info" default="/camera/rgb/camera_info" doc="with detector:=landmarks: the RGB CameraInfo"/>
  <arg name="aligned_depth" default="" doc="with detector:=landmarks: depth registered to the RGB image (optional)"/>
  <arg name="mount" default="false" doc="with camera:=external: publish base -> camera_link (config/camera_mount.yaml)"/>
  <arg name="arm" default="kinova" doc="kinova (the Jaco on USB) | pybullet (simulation)"/>
  <arg name="variant" default="j2n6s300" doc="j2n6s300 (Jaco2) | jaco_v1"/>
  <arg name="mode" default="tracking" doc="tracking (tool follows the palm) | joystick"/>
  <arg name="rviz" default="false" doc="rviz with the arm and the palm/target/tool markers (needs a display)"/>
  <arg name="gui" default="false" doc="with arm:=pybullet: the PyBullet window (needs a display)"/>
  <arg name="sim_time" default="false" doc="with arm:=pybullet: the simulation's /clock drives every node"/>
  <arg name="real_time_factor" default="1.0" doc="with sim_time: simulated seconds per wall second"/>
  <param name="robot_description" textfile="$(find jaco_description)/urdf/$(arg variant).urdf"/>
  <node name="robot_state_publisher" pkg="robot_state_publisher" type="robot_state_publisher"/>
  <include file="$(dirname)/hw_interface.launch">
    <arg name="type" value="$(arg arm)"/>
    <arg name="urdf" value="$(find jaco_description)/urdf/$(arg variant).urdf"/>
    <arg name="gui" value="$(arg gui)"/>
    <arg name="sim_time" value="$(arg sim_time)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
  </include>
  <include file="$(dirname)/$(arg camera).launch" unless="$(eval camera == 'external' or detector == 'in_camera')"/>
  <include file="$(dirname)/synthetic_camera.launch" if="$(eval detector == 'in_camera')">
    <arg name="detect_in_process" value="true"/>
  </include>
  <include file="$(dirname)/external.launch" if="$(eval camera == 'external')">
    <arg name="mount" value="$(arg mount)"/>
  </include>
  <include file="$(dirname)/detector.launch">
    <arg name="depth" value="$(arg depth)"/>
    <arg name="camera_info" value="$(arg camera_info)"/>
    <arg name="rgb" value="$(arg rgb)"/>
    <arg name="detector" value="$(arg detector)"/>
    <arg name="rgb_camera_info" value="$(arg rgb_camera_info)"/>
    <arg name="aligned_depth" value="$(arg aligned_depth)"/>
  </include>
  <include file="$(dirname)/regulator.launch">
    <arg name="mode" value="$(arg mode)"/>
  </include>
  <param name="regulator/urdf" value="robot_description"/>
  <node name="rviz" pkg="rviz" type="rviz" args="-d $(find jaco_description)/rviz/jaco.rviz" if="$(arg rviz)"/>
</launch>
