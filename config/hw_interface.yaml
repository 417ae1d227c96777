# hw_interface node (jaco_hw_interface): the ros_control-style loop around one backend.
hw_interface:
  type: pybullet              # backend: pybullet (simulation) | kinova (the real Jaco over USB) | kinova_ros (a running kinova-ros driver)
  rate: 100.0                 # [Hz] read -> write loop; the Jaco needs exactly 100
  watchdog_timeout: 0.05      # [s] a velocity command older than this commands zero (at most 0.5)
  acceleration_limit: 15.0    # [rad/s^2] of every joint's executed command; every stop decelerates at it
  absurd_velocity_factor: 1.5 # [-] a velocity command beyond this x a joint's limit is refused (arm stops); below: scaled
  urdf_path: ""               # URDF file; empty = the /robot_description parameter
  arm_joints: [j2n6s300_joint_1, j2n6s300_joint_2, j2n6s300_joint_3, j2n6s300_joint_4, j2n6s300_joint_5, j2n6s300_joint_6]
  finger_joints: [j2n6s300_joint_finger_1, j2n6s300_joint_finger_2, j2n6s300_joint_finger_3]
  home: [4.8047, 2.9248, 1.0020, 4.2032, 1.4458, 1.3233]  # [rad] Kinova's home, arm joint order
  homing_speed_fraction: 0.3  # [-] of each joint's URDF velocity limit
  reconnect_interval: 1.0     # [s] between reconnection attempts after a hardware fault
  publish_clock: false        # publish /clock from the loop (set /use_sim_time true for the other nodes)
  real_time_factor: 1.0       # [-] with publish_clock: simulated seconds per wall second
  diagnostics_rate: 1.0       # [Hz] /diagnostics
  pybullet:
    gui: false                # PyBullet window (needs a display)
    physics_rate: 240.0       # [Hz] fixed physics step, independent of the loop rate
    gravity: 9.81             # [m/s^2]
    initial_position: [4.8047, 2.9248, 1.0020, 4.2032, 1.4458, 1.3233]  # [rad] arm at start
    default_effort: 30.0      # [N m] motor effort where the URDF gives none
    table: true               # table under the base and a cube to grasp
    table_center: [0.1, -0.3] # [m] (x, y) in the base frame
    table_size: [1.0, 1.0, 0.04]  # [m] (x, y, thickness)
    table_top: 0.0            # [m] height of the table top in the base frame
    object_position: [0.25, -0.45]  # [m] (x, y) of the cube on the table
    object_size: 0.05         # [m] cube edge
    object_mass: 0.05         # [kg]
    friction: 2.5             # [-] lateral friction of the finger pads (rubber), cube and table
  kinova:
    sdk_path: /opt/kinova/API/USBCommandLayerUbuntu.so  # Kinova's SDK library
    serial: ""                # arm serial number; empty = the first arm found
    check_usb: true           # look for USB vendor 0x22CD first, for a one-line diagnosis
    finger_closed: 6800.0     # [ticks] finger reading when closed: ~6800 Jaco2, ~5400 Jaco v1
    finger_speed: 3000.0      # [ticks/s] fastest finger velocity sent (0..6800 ticks in ~2.3 s)
    start_timeout: 5.0        # [s] keep retrying InitAPI/GetDevices this long at start (the SDK's intermittent error 1015)
    start_retry_interval: 0.5 # [s] pause between those attempts
    init_fingers: false       # InitFingers at start: opens and closes the fingers (drops a held object); once after power-up
    home_on_start: false      # MoveHome at start when the arm is retracted or not initialised (the arm moves); false = refuse to start
    home_timeout: 30.0        # [s] longest wait for the arm to report ready after MoveHome
  kinova_ros:                 # through a running kinova-ros driver (roslaunch kinova_bringup kinova_robot.launch)
    prefix: j2n6s300          # kinova-ros robot name: node /<prefix>_driver, joints <prefix>_joint_<i>, <prefix>_joint_finger_<i>
    state_timeout: 0.25       # [s] a driver joint state older than this is a link fault: arm stopped, no /joint_states (the driver publishes every 0.1 s)
    start_timeout: 5.0        # [s] wait this long for the driver's first joint state
    home_on_start: false      # call in/home_arm at start: the arm moves to Kinova's home, the fingers open and close
    home_timeout: 30.0        # [s] longest wait for in/home_arm to appear, and for the arm to rest after it
    finger_closed_angle: 1.3963  # [rad] the driver's finger joint angle when closed (6800 ticks x 80/6800 deg)
    finger_closed_ticks: 6800.0  # [ticks] finger goal for closed: ~6800 Jaco2, ~5400 Jaco v1
    finger_goal_step: 0.05    # [-] smallest gripper change (closure 0..1) that sends a finger goal
    finger_goal_interval: 1.0 # [s] between finger goals (each holds the arm while the fingers move)
  keep_out:                   # Cartesian keep-out zones, checked on every executed command (after every other limit);
                              # the same zones as regulator.yaml's keep_out, braked later (the regulator brakes first)
    enabled: true             # false = no zones
    base_link: j2n6s300_link_base  # the zones' frame; the chain from it to the first point must move with arm_joints
    points: [j2n6s300_end_effector, j2n6s300_link_5]  # link origins kept out: the tool, the wrist (joint 5)
    table_top: 0.0            # [m] table plane height (= pybullet/table_top) ...
    table_margin: 0.005       # [m] ... the points stay this far above it (0.02 stopped the demo's grasp, see regulator.yaml)
    base_radius: 0.12         # [m] cylinder round the base's z axis (base 0.05 m + 0.07 m for the gripper) ...
    base_height: 0.35         # [m] ... up to just above the shoulder actuator
    box_min: [-0.95, -0.95, -0.5]  # [m] workspace box the points stay inside: lowest corner
    box_max: [0.95, 0.95, 1.25]    # [m] highest corner (the Jaco reaches 0.9 m)
    deceleration: 2.0         # [m/s^2] a point heading for a zone brakes at this (later than the regulator's 0.5)
    stop_distance: 0.001      # [m] its approach stops this far outside the zone (the regulator's: 2 mm)
