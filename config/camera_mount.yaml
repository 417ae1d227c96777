# Where the camera is: its body frame camera_link (REP 103: x forward along the view, y left, z up) in the robot's
# base frame, published as a static tf by the camera_mount node (launch/camera_mount.launch, included by the
# project's own camera launch files; declared in jaco_hand_teleop/camera/camera_mount.py). Measure it, or run
# `calibrate_camera_mount` once, which rewrites this file with the fitted pose.
camera_mount:
  parent_frame: j2n6s300_link_base  # robot base frame
  frame: camera_link             # camera body frame
  xyz: [0.0, 0.4, 0.5]           # [m] on a stand 0.4 m to the robot's left (+y), 0.5 m above the base
  rpy: [0.0, 0.0, 0.0]           # [rad] fixed-axis roll, pitch, yaw: looking forward (+x_base) at the user
                                 # who stands in front of the robot, facing it
  optical_frames: [camera_depth_optical_frame]  # published below camera_link with the drivers' rotation
                                 # rpy (-pi/2, 0, -pi/2); set per camera by its launch file
