"""Open hand or closed fist, from how far the hand reaches beyond the palm centre towards the fingers."""
from dataclasses import dataclass

import numpy as np

from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.hand_parts import HandParts
from jaco_hand_teleop.detection.palm_pose import PalmPose, hand_points

MAX_POINTS = 500        # the reach is measured on about this many sub-sampled hand points
REACH_PERCENTILE = 99.0  # robust "farthest point" (single noisy pixels do not count)
MAX_REACH = 0.22         # [m] points farther from the palm centre than this belong to something else


@dataclass(frozen=True)
class OpennessEstimate:
    """The open/closed decision and the feature behind it."""

    is_open: bool
    confidence: float  # [0.5..1]
    reach: float       # [m] farthest hand point (not forearm) from the palm surface point, towards the fingers


def classify_openness(parts: HandParts, pose: PalmPose, intrinsics: CameraIntrinsics,
                      cfg: DetectorConfig) -> OpennessEstimate:
    """Open when the hand reaches farther than ``cfg.open_reach`` [m] from the palm centre on the fingers' side
    (extended fingers: ~0.14 m; a fist: ~0.06 m), in 3-D so that a tilted hand is not foreshortened; the
    confidence grows logistically with the distance from that threshold (``cfg.open_reach_scale`` [m])."""
    points = hand_points(parts, parts.mask & ~parts.forearm, intrinsics, MAX_POINTS)
    offsets = points - pose.surface_point
    if pose.direction_cue != "none":
        offsets = offsets[offsets @ pose.finger_axis >= 0.0]
    distances = np.linalg.norm(offsets, axis=1)
    distances = distances[distances <= MAX_REACH]
    k = int(REACH_PERCENTILE / 100.0 * (distances.size - 1))
    reach = float(np.partition(distances, k)[k]) if distances.size else 0.0
    margin = (reach - cfg.open_reach) / cfg.open_reach_scale
    confidence = 1.0 / (1.0 + np.exp(-abs(margin)))
    return OpennessEstimate(is_open=bool(margin > 0), confidence=float(confidence), reach=reach)
