# Parameters of the realsense node (jaco_hand_teleop/scripts/realsense), declared in
# jaco_hand_teleop/camera/realsense_config.py. bag:=FILE (launch/realsense.launch) plays a recording instead.
realsense:
  bag: ""                        # recording to play (.bag, or .db3 as librealsense >= 2.57 writes); "" = live camera
  serial: ""                     # serial number of the camera; "" = the first one found
  width: 640                     # [px] stream size (live camera; a recording plays what it holds)
  height: 480                    # [px]
  fps: 30                        # [Hz] frame rate (live camera)
  publish_rgb: true              # also publish /camera/rgb/image_raw (rgb8) and its camera_info
  align_to_color: true           # depth reprojected into the colour camera (depth and RGB share one frame)
  frame_id: camera_color_optical_frame   # frame of the images when aligned (x right, y down, z forward)
  depth_frame_id: camera_depth_optical_frame  # frame of the depth image when align_to_color is false
  repeat: false                  # play the recording in a loop (else the node ends with it)
  frame_timeout: 1.0             # [s] live camera: no frame for this long ends the node (exit 1); recording: its end
