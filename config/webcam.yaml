# Parameters of the webcam node (jaco_hand_teleop/scripts/webcam), declared in
# jaco_hand_teleop/camera/webcam_config.py. Publishes /camera/rgb/image_raw and /camera/rgb/camera_info.
webcam:
  device: "0"                    # V4L2 camera index ("0") or /dev/videoN; any other string is a video file played back
  width: 640                     # [px] requested capture width (0 = the camera's default; a file keeps its own size)
  height: 480                    # [px] requested capture height (0 = the camera's default)
  fps: 0.0                       # [Hz] requested camera rate / playback rate of a file (0 = the camera's default,
                                 #      the file's own rate)
  loop: false                    # a video file starts over at its end (false: the node exits 0 there)
  encoding: rgb8                 # rgb8 | bgr8
  frame_id: camera_rgb_optical_frame  # frame of the image (x right, y down, z forward)
  calibration_file: ""           # camera_calibration YAML (image_width, camera_matrix, distortion_coefficients, ...);
                                 # scaled to the streamed size when its aspect ratio matches; "" = horizontal_fov
  horizontal_fov: 1.0472         # [rad] (60 deg) field of view across the image without a calibration file: a
                                 # typical webcam has 55-78 deg; a wrong value scales the hand's distance (z) by
                                 # tan(true/2) / tan(this/2), about +-25 % over that range (x, y barely change)
  frame_timeout: 2.0             # [s] a camera that delivers no frame this long stops the node (exit 1)
