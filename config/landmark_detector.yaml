# landmark_detector node (jaco_hand_teleop/scripts/landmark_detector) and `detect_hand --detector landmarks`.
# Every key is a field of jaco_hand_teleop.detection.landmark_detector_config.LandmarkDetectorConfig.
landmark_detector:
  # Topics (remap in launch/detector.launch): subscribes /camera/rgb/image_raw, /camera/rgb/camera_info and, with
  # depth_image: true, /camera/depth/image_raw (registered to the colour image); publishes /hand.
  depth_image: false        # use the registered depth image for the palm's depth (else the palm size below)
  max_hands: 1              # hands MediaPipe looks for (the largest is reported; each one costs ~10 ms)
  model_complexity: 1       # MediaPipe landmark model: 0 lite, 1 full
  min_detection_confidence: 0.5  # [0..1] palm detector score to report a hand
  min_tracking_confidence: 0.5   # [0..1] landmark presence score to keep tracking without a new palm detection
  palm_length: 0.095        # [m] wrist to middle-finger knuckle of the user (adults ~0.085-0.11): without a depth
                            #     image the distance is proportional to it; measure yours (docs/landmarks.md)
  extension_threshold: 1.1  # [1] tip-to-wrist / PIP-to-wrist ratio above which a finger counts as extended
                            #     (straight fingers 1.3-1.4, curled 0.6-0.9 on the real photos)
  extension_scale: 0.05     # [1] ratio margin that counts a finger 73 % extended
  plane_rms_scale: 0.01     # [m] palm plane residual at which the orientation confidence halves
  min_range: 0.2            # [m] nearer depth readings are holes
  max_range: 4.0            # [m] farther depth readings are holes
  depth_offset_open: 0.016  # [m] palm centre behind the depth seen at it, open hand (half the palm's thickness)
  depth_offset_closed: 0.035  # [m] the same for a fist (the curled fingers lie in front of the palm)
  depth_disc: 0.25          # [palm lengths] radius of the disc at the palm centre whose median depth is used
  depth_max_age: 0.1        # [s] a depth image farther in time than this from the colour image is not used
