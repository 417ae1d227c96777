# Parameters of the kinect node (jaco_hand_teleop/scripts/kinect), declared in
# jaco_hand_teleop/camera/kinect_config.py. Set FAKENECT_PATH=<dump dir> to play a fakenect dump back instead.
kinect:
  library: ""                    # libfreenect.so.0.5 to load; "" = Debian's (fakenect's when FAKENECT_PATH is set)
  device_index: 0                # which Kinect, when several are attached
  frame_id: camera_depth_optical_frame  # frame of the depth image (the IR camera; x right, y down, z forward)
  rgb_frame_id: camera_rgb_optical_frame  # frame of the RGB image (a separate camera, not registered to depth)
  rgb_in_depth: [0.025, 0.0, 0.0]  # [m] RGB camera origin in the depth optical frame, axes parallel (nominal
                                   # Kinect v1 baseline, published as a static tf; calibrate for registration)
  publish_rgb: true              # also stream and publish /camera/rgb/image_raw
  min_range: 0.4                 # [m] nearer readings are published as 0 (no reading)
  max_range: 4.0                 # [m] farther readings are published as 0 (the Kinect's depth noise grows as z^2)
  frame_timeout: 1.0             # [s] warn when no depth frame came for this long
