# hand_detector node (jaco_hand_teleop/scripts/hand_detector) and the detect_hand tool.
# Every key is a field of jaco_hand_teleop.detection.detector_config.DetectorConfig (ranges are checked there).
hand_detector:
  # Topics (remap in the launch file): subscribes depth = /camera/depth/image_raw (16UC1 [mm] or 32FC1 [m])
  # and camera_info = /camera/depth/camera_info; publishes /hand and /hand_detector/debug_image (rgb8).
  min_range: 0.4            # [m] nearer readings are holes (Kinect v1 minimum)
  max_range: 4.0            # [m] farther readings are holes
  coarse_spacing: 0.0069    # [rad] angle between coarse search samples (4 px at the Kinect's 580 px focal length)
  dense_fraction: 0.6       # [0..1] fewer readings than this among the pixels near readings: a sparse image
                            #     (active stereo at range, e.g. RealSense SR305 ~20 %), whose holes are filled
  hole_fill: 0.02           # [m] in a sparse image, gaps up to ~2x this wide (at 1 m) inside a surface are filled
  jump_base: 0.02           # [m] depth step that separates two objects
  jump_per_m2: 0.01         # [1/m] growth of that step with depth squared
  max_hand_distance: 2.0   # [m] the user's hand is nearer than this (farther objects are background)
  min_hand_area: 0.003      # [m^2] smallest visible hand (+ forearm)
  max_hand_area: 0.06       # [m^2] larger objects are cut to a depth band behind their nearest point
  hand_depth_band: 0.2      # [m] that band
  min_free_outline: 0.5      # [0..1] share of the outline bordering holes or farther objects
  min_palm_radius: 0.02     # [m] inscribed palm radius limits of a hand
  max_palm_radius: 0.065    # [m]
  arm_prior: silhouette     # silhouette: a free-standing silhouette's arm leaves it where it runs out of the image
                            # (any side), else downwards; below: always downwards; none: no prior
  thick_radius: 0.03        # [m] parts wider than this (radius) are palm or arm, never a finger
  palm_search_radius: 0.09  # [m] the palm centre is looked for this far from the palm's top
  # Scored choice of the palm among the silhouette's width maxima (bench/calibrate_detector.py, seeds 7 and 8:
  # 93.9 % of the silhouettes refine to the right palm with these, 94.3 % with its own fit 1.75/7.58/23.3,
  # which loses hands cut by the image border: these kept)
  palm_choice_prior: 2.71   # [score] for the arm prior's pick
  palm_choice_depth: 9.71   # [score/m] lost per metre behind the object's nearest point
  palm_choice_height: 14.53 # [score/m] lost per metre below the object's top
  palm_model: builtin      # learned palm choice (bench/train_detector_models.py): builtin, none (the scored
                           # choice above alone) or the path of a .npz model
  finger_width_ratio: 0.5   # [palm radii] thinner parts are fingers
  forearm_distance_ratio: 1.7  # [palm radii] thick parts farther than this are forearm
  hand_reach_ratio: 3.6     # [palm radii] the hand is looked at within this distance of the palm centre
  open_reach: 0.0867        # [m] reach beyond the palm centre above which the hand is open
  open_reach_scale: 0.01    # [m] reach margin that gives 73 % confidence
  open_finger_area: 0.94     # [palm radii^2] thin (finger) area an open hand shows at least (~4 typical)
  open_plane_rms: 0.0022    # [m] a hand cut by the image border and not clearly open (short reach or no
                            #     fingers) is open below this palm plane residual (bench/calibrate_detector.py)
  open_plane_rms_scale: 0.001  # [m] residual margin that gives 73 % confidence
  openness_model: builtin  # learned open/closed decision over the rule's features and the depth around the palm
                           # (bench/train_detector_models.py): builtin, none (the rule above alone) or a .npz path
  # Calibrated with bench/calibrate_detector.py (seeds 7 and 8, not the benchmark's seed): the palm centre lies
  # behind the mean visible point of the palm disc, along the viewing ray (half the palm's thickness; for a fist
  # also the curled fingers in front of it). The baseline detector adds palm_offset_open to its depth.
  palm_offset_open: 0.0161   # [m] open hand
  palm_offset_closed: 0.0520 # [m] fist, less fist_front_weight times the disc's depth behind the fist's front
  fist_front_weight: 0.799  # [0..1.5] (the palm centre keeps its distance behind the curled fingers)
  plane_rms_scale: 0.006    # [m] plane-fit residual at which orientation confidence halves
  track_window: 0.25        # [m] half-width of the search window around the predicted hand
  track_depth_window: 0.2   # [m] depth half-range of that window
  track_max_jump: 0.2       # [m] farther from the prediction starts a new track
  track_timeout: 0.5        # [s] without a hand for this long: full search
