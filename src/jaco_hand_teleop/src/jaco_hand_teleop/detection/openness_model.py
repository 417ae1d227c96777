"""The learned open/closed decision: a boosted-tree model that sees the rule's features
(:mod:`openness_classifier`) and the depth around the palm, and so also judges hands cut by the image border
and palms placed off the hand."""
from dataclasses import replace
from typing import Tuple

import numpy as np

from jaco_hand_teleop.detection.boosted_trees import BoostedTrees
from jaco_hand_teleop.detection.depth_context import context_names, relative_depth, ring_samples
from jaco_hand_teleop.detection.depth_image import DepthImage
from jaco_hand_teleop.detection.openness_classifier import OpennessEstimate
from jaco_hand_teleop.detection.palm_pose import PalmPose

CUE_NAMES = ("reach", "finger_area", "cut", "plane_rms", "front_gap", "palm_radius", "depth", "rule_open")
FEATURE_NAMES = CUE_NAMES + context_names("depth")


def openness_features(image: DepthImage, rule: OpennessEstimate, pose: PalmPose, palm_radius: float,
                      focal: float, arm_direction: Tuple[float, float] = (1.0, 0.0)) -> np.ndarray:
    """The FEATURE_NAMES row of one hand: the rule's estimate ``rule`` and the palm's ``pose`` ([m], [palm
    radii^2]), the palm radius [m], and the coarse ``image``'s depth on rings around the palm centre relative to
    the palm surface [m] (camera focal length ``focal`` [px]), turned towards ``arm_direction`` (unit (row, col),
    palm -> arm)."""
    depth = np.array([pose.surface_point[2]])
    samples = ring_samples(np.array([pose.pixel[1] / image.step]), np.array([pose.pixel[0] / image.step]), depth,
                           focal / image.step, image.coarse.shape, arm_direction)
    cues = [rule.reach, rule.finger_area, float(rule.cut), pose.plane_rms, pose.front_gap, palm_radius,
            float(depth[0]), float(rule.is_open)]
    return np.concatenate([cues, relative_depth(image.coarse, samples, depth)[0]])


class OpennessModel:
    """Open or closed from a :class:`BoostedTrees` model over FEATURE_NAMES (probability of "open";
    bench/train_detector_models.py fits it)."""

    def __init__(self, model: BoostedTrees):
        self.model = model

    def classify(self, image: DepthImage, rule: OpennessEstimate, pose: PalmPose, palm_radius: float,
                 focal: float, arm_direction: Tuple[float, float] = (1.0, 0.0)) -> OpennessEstimate:
        """``rule`` with the model's decision and confidence [0.5..1] in place of the rule's (``arm_direction``:
        unit (row, col), palm -> arm)."""
        p_open = float(self.model.probability(
            openness_features(image, rule, pose, palm_radius, focal, arm_direction)[None])[0])
        return replace(rule, is_open=p_open >= 0.5, confidence=max(p_open, 1.0 - p_open))
