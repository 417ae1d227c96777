"""Hand detector core: palm pose and open/closed hand from one depth image (pure numpy/OpenCV, no rospy).

Pipeline, one concept per module: ``depth_image`` (validation, coarse copy) -> ``candidate_segmentation``
(depth-discontinuity components on the coarse image, split from the body) -> ``hand_parts`` (palm disc,
fingers and forearm at full resolution around the candidate) -> ``palm_pose`` (centre, plane-fit normal,
direction to the fingers) and ``openness_classifier`` -> ``hand_tracker`` (search window, recovery), composed
by ``hand_detector.HandDetector``. ``baseline_detector`` is the plain reference method for the benchmark."""
