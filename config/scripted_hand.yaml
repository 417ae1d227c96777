# Parameters of the scripted_hand node (jaco_hand_teleop/scripts/scripted_hand), declared in
# jaco_hand_teleop/control/scripted_hand_routine.py. The routine: absent, hold still (the regulator engages),
# out-and-back moves along optical x, y, z, close the fist, open, leave; then again if loop is true.
scripted_hand:
  rate_hz: 30.0                  # [Hz] publication rate (the Kinect's frame rate)
  frame_id: camera_depth_optical_frame  # frame of the published palm (x right, y down, z forward)
  start: [0.0, 0.0, 0.8]         # [m] palm position while holding still
  amplitude: 0.1                 # [m] length of each out-and-back move
  move_time: 3.0                 # [s] duration of each out-and-back move
  absent_time: 1.0               # [s] no hand at the start and after leaving
  hold_time: 1.5                 # [s] hold still (engage dwell is 0.5 s)
  fist_time: 1.5                 # [s] fist closed, then the same time open
  loop: true                     # repeat the routine
