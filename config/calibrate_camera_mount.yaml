# Parameters of the camera-mount calibration tool (jaco_hand_teleop/scripts/calibrate_camera_mount, started by
# launch/calibrate_camera_mount.launch), declared in jaco_hand_teleop/control/camera_mount_calibration_config.py.
# The arm takes the tool to 7 poses (the start, then joints 1-3 each moved by -/+ step); at each the user holds the
# palm against the gripper until the detector sees it steadily; the fit is written to config/camera_mount.yaml.
calibrate_camera_mount:
  urdf: robot_description        # the arm model (robot_description, a Jaco variant or a URDF path)
  base_link: j2n6s300_link_base  # robot base frame (the mount's parent)
  tip_link: j2n6s300_end_effector  # tool frame
  step: 0.3                      # [rad] move of each of joints 1-3 away from the start (about 10-15 cm of tool)
  limit_margin: 0.1              # [rad] the poses stay this far inside the joint limits
  move_time: 4.0                 # [s] duration of each move (/joint_trajectory)
  settle_time: 1.0               # [s] wait after each move before looking for the palm
  hold_time: 1.5                 # [s] palm seen steadily this long = one point pair
  still_radius: 0.01             # [m] "steadily": every observation within this of their median
  min_confidence: 0.5            # [0..1] observations less sure to be a hand are not used
  pose_timeout: 30.0             # [s] no steady palm by then: the pose is skipped (4 of 7 are needed)
  tool_offset: [0.0, 0.0, 0.0]   # [m] the point the camera sees (palm centre, gripper) in the tool frame
  max_rms: 0.03                  # [m] a worse fit is printed but not written
  output: ""                     # camera_mount YAML to write; "" = config/camera_mount.yaml of this repository
