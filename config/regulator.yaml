# Parameters of the regulator node (jaco_hand_teleop/scripts/regulator); declared, with ranges, in
# jaco_hand_teleop/control/regulator_config.py. Loaded as the node's private parameters (launch/regulator.launch).
regulator:
  # --- robot model
  urdf: j2n6s300                 # robot_description (the parameter robot_state_publisher reads), a
                                 # jaco_description variant (j2n6s300, jaco_v1, thesis) or a URDF file path
  base_link: j2n6s300_link_base  # chain base link (the command's and markers' frame)
  tip_link: j2n6s300_end_effector  # chain tip link (the tool)
  # --- loop
  rate_hz: 100.0                 # [Hz] command rate (Kinova's SDK wants 100 Hz streaming)
  mode: tracking                 # tracking | joystick (thesis 2.1)
  controller: p                  # p | pi (the thesis's recursive PI, eq. 5.31)
  p_gain: 0.04                   # [1 per step] fraction of the error corrected each step (x rate_hz = 4 1/s)
  pi_k_i: -0.2154                # [1 per step] K_I of u(i) = K_I u(i-1) + K_I (e(i) - e(i-1)) + K_P e(i)
  pi_k_p: 0.3197                 # [1 per step] K_P of the same
  track_orientation: false       # true: 6-DOF arms also follow the palm's rotation (when the detector knows it)
  feedforward: true              # tracking: add the palm's filtered velocity (mapped to the tool) to the P command,
                                 # so the tool does not trail a moving hand by 1/(p_gain x rate_hz); never past the
                                 # target within a step (no overshoot on a step)
  feedforward_cutoff: 5.0        # [Hz] low-pass of the palm velocity it uses (the filtered palm's rate of change)
  # --- camera -> robot base: looked up in tf, base_link -> the frame of each /hand (the camera's driver, or
  # the camera_mount node from config/camera_mount.yaml for the project's own cameras); none = the arm stays stopped
  motion_scale: 0.5              # [1] tool displacement per palm displacement
  # --- hand input
  hand_period_range: [0.01, 0.1] # [s] floor and ceiling of the camera's period, measured as the median of the
                                 # last 30 arrival intervals of /hand (the ceiling until 3 are measured)
  hand_gap_periods: 1.25         # [periods] input older than this slows the arm to a stop, keeping the
                                 # engagement: tracking resumes with the next observation (42 ms at 30 Hz)
  hand_lost_periods: 6.0         # [periods] input older than this is a loss: state hand_lost (200 ms at 30 Hz)
  hand_stamp_tolerance: 0.5      # [s] |arrival - stamp| beyond this is refused (clocks unsynchronised, or the
                                 # image is that old); ages use the arrival time, so a smaller offset is harmless
  hand_depth_range: [0.2, 5.0]   # [m] palm depth (optical z) outside this is refused (the camera's range)
  hand_max_off_axis: [0.8, 0.65] # [rad] palm angle off the optical axis, horizontal and vertical, beyond which
                                 # it is refused (half the field of view + margin; Kinect v1 0.50/0.38, D435 0.76/0.51)
  hand_max_speed: 3.0            # [m/s] a palm jump faster than this between two observations is refused ...
  hand_position_noise: 0.03      # [m] ... beyond this allowance for detection jitter
  quaternion_tolerance: 0.05     # [1] a palm orientation claimed (orientation_confidence >= the threshold below)
                                 # with | |q| - 1 | above this is refused
  joint_state_timeout: 0.1       # [s] older joint states stop the arm (the state kept: resumes when they come) ...
  joint_state_lost_after: 0.5    # [s] ... and after this long without fresh ones the state is error
  min_confidence: 0.3            # [0..1] observations less sure to be a hand count as "no hand"
  orientation_min_confidence: 0.5  # [0..1] palm orientation used only above this
  filter_min_cutoff: 1.0         # [Hz] One Euro filter on the palm position: cutoff when still
  filter_beta: 5.0               # [Hz per m/s] ... cutoff increase with speed (less lag when moving)
  filter_d_cutoff: 1.0           # [Hz] ... cutoff of the speed estimate
  orientation_filter_min_cutoff: 1.0  # [Hz] same for the palm orientation
  orientation_filter_beta: 0.5   # [Hz per rad/s]
  gripper_switch_frames: 3       # [frames] open/closed must hold this long before the gripper follows
  gripper_open_value: 0.0        # [0..1] gripper command for an open hand
  gripper_closed_value: 1.0      # [0..1] gripper command for a closed fist
  # --- engage and clutch
  engage_dwell: 0.5              # [s] hand still this long engages
  engage_still_radius: 0.02      # [m] "still" = palm within this distance of where the dwell began
  disengage_distance: 0.35       # [m] palm farther than this from the engage point disengages (0 = never)
  reacquire_time: 0.5            # [s] a hand back within this time after a loss resumes without re-engaging
  # --- joystick mode
  joystick_radius: 0.05          # [m] dead-zone sphere around the engage point
  joystick_ramp: 0.10            # [m] beyond the sphere the speed rises over this distance ...
  joystick_max_speed: 0.10       # [m/s] ... to this tool speed
  # --- limits
  tool_speed_cap: 0.15           # [m/s] tool linear speed (the Jaco's top speed; at most 0.25)
  tool_angular_speed_cap: 1.0    # [rad/s] tool angular speed
  joint_acceleration_limit: 2.0  # [rad/s^2] per joint, speeding up and slowing down while engaged
  stop_deceleration: 12.0        # [rad/s^2] per joint, every stop (input lost, late or refused, stall; IEC 60204-1
                                 # category 2). Keep it at or below hw_interface's acceleration_limit (15)
  joint_velocity_fraction: 1.0   # [0..1] of the URDF velocity limits
  joint_limit_margin: 0.05       # [rad] no joint comes closer than this to a limit; on top, a joint moving outwards
                                 # keeps the room it needs to stop at joint_acceleration_limit (grows with speed)
  # --- velocity IK (singular-value-filtered least squares, one SVD per step)
  orientation_length: 0.2        # [m] a rad/s of tool rotation weighs like this many m/s
  singular_band: 0.08            # [0..1] a task direction whose singular value is below this fraction of the
                                 # largest is damped (status SINGULARITY when that loses a noticeable part)
  damping_max: 0.02              # [0..1] damping at a zero singular value, as a fraction of the largest; it rises
                                 # smoothly from 0 at the band edge (no stop: the arm can always move on or away)
  null_space_gain: 0.3           # [rad/s] joint centring speed for redundant arms
  # --- go to pose (service ~go_to_pose, jaco_hand_teleop/GoToPose)
  go_to_pose_speed_fraction: 0.3  # [0..1] of each joint's velocity limit, when the request gives none
  go_to_pose_time_budget: 0.2    # [s] for the joint solution (global IK: the current joints, then random starts)
  # --- outputs
  status_rate_hz: 2.0            # [Hz] status is published on every change and at least at this rate
  marker_rate_hz: 10.0           # [Hz] rviz markers (0 = none)
  # --- Cartesian keep-out zones (declared in jaco_hand_teleop/control/keep_out_config.py; hw_interface keeps the
  # same zones on what it executes, braking later): the points never enter them, a point inside may only move out
  keep_out:
    enabled: true                # false = no zones
    base_link: j2n6s300_link_base  # the zones' frame (must be base_link above)
    points: [j2n6s300_end_effector, j2n6s300_link_5]  # link origins kept out: the tool (level with the open
                                 # fingertips, 2 mm above them) and the wrist (joint 5); the first is the tool
    table_top: 0.0               # [m] table plane height (hw_interface.yaml pybullet/table_top) ...
    table_margin: 0.005          # [m] ... the points stay this far above it: the open fingertips are 2 mm below the
                                 # tool point, so they stay 5 mm over the table; 0.02 held the demo's grasp of its
                                 # 50 mm cube at 22 mm and the cube slipped out (rose 54 mm, not picked up)
    base_radius: 0.12            # [m] cylinder round the base's z axis: base and shoulder are 0.05 m in radius,
                                 # plus 0.07 m for the gripper around the tool point (fingers open 0.055 m)
    base_height: 0.35            # [m] ... up to the shoulder actuator's top (joint 2 at 0.2755 m + 0.05 m) + 0.025 m
    box_min: [-0.95, -0.95, -0.5]  # [m] workspace box the points stay inside (the Jaco reaches 0.9 m from
    box_max: [0.95, 0.95, 1.25]  # [m]   its shoulder, which is 0.28 m up): lowest and highest corner
    deceleration: 0.5            # [m/s^2] a point heading for a zone brakes at this (0.15 m/s stops in 23 mm)
    stop_distance: 0.002         # [m] its approach stops this far outside the zone
