# Parameters of the synthetic_camera node (jaco_hand_teleop/scripts/synthetic_camera), declared in
# jaco_hand_teleop/camera/synthetic_camera_config.py; the routine sub-section in
# jaco_hand_teleop/control/scripted_hand_routine.py (ScriptedHandConfig; its rate_hz and frame_id are unused here).
synthetic_camera:
  rate_hz: 30.0                  # [Hz] frame rate (the Kinect's)
  frame_id: camera_depth_optical_frame  # frame of images, camera_info and truth (x right, y down, z forward)
  mode: routine                  # routine (the demo routine below) | random (random scenes, for tests)
  random_hold_time: 1.0          # [s] mode random: how long each random scene is shown
  noise: true                    # Kinect sensor model (quantisation, shadows, edge holes, 0.4-4 m range)
  publish_rgb: true              # also render and publish /camera/rgb/image_raw
  seed: 0                        # seed of the noise and of the random scenes
  detect_in_process: false       # also run the hand detector on each frame and publish /hand (parameters: the
                                 # hand_detector sub-section, config/detector.yaml; launch detect_in_process:=true)
  routine:                       # absent, hold still (engage), moves along x, y, z, fist, open, leave; repeat
    start: [0.0, 0.0, 0.7]       # [m] palm centre while holding still (middle of the view, 0.7 m away)
    amplitude: 0.1               # [m] length of each out-and-back move
    move_time: 3.0               # [s] duration of each move
    absent_time: 1.0             # [s] no hand at the start and after leaving
    hold_time: 1.5               # [s] hold still
    fist_time: 1.5               # [s] fist closed, then the same time open
    loop: true                   # repeat the routine
