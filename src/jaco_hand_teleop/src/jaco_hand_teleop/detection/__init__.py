"""Hand detector core: palm pose and open/closed hand from one depth image (pure numpy/OpenCV, no rospy).

Pipeline, one concept per module: ``depth_image`` (validation, coarse copy) -> ``candidate_segmentation``
(depth-discontinuity components on the coarse image, split from the body, palm hypotheses scored by
``palm_choice``) -> ``palm_chooser`` (the learned ranking of those hypotheses, from ``depth_context`` rings) ->
``hand_parts`` (palm disc, fingers and forearm on a crop around the candidate, sub-sampled for near hands) ->
``palm_pose`` (disc centroid, plane-fit normal, direction to the fingers; a fist's frame from the forearm
direction) and ``openness_classifier`` (the rule) with ``openness_model`` (the learned decision) ->
``hand_tracker`` (search window, recovery), composed by ``hand_detector.HandDetector``; the palm centre is the
disc centroid pushed back along the viewing ray (offsets from bench/calibrate_detector.py). ``boosted_trees``
evaluates the learned models that ``detector_models`` loads (fitted by bench/train_detector_models.py).
``baseline_detector`` is the plain reference method for the benchmark."""
