"""Open hand or closed fist, from how far the hand reaches beyond the palm centre towards the fingers, or, when
the image border may have cut the fingers off, from how flat the palm is."""
from dataclasses import dataclass

import numpy as np

from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.hand_parts import HandParts, image_border_sides
from jaco_hand_teleop.detection.palm_pose import PalmPose, hand_points

MAX_POINTS = 500        # the reach is measured on about this many sub-sampled hand points
REACH_PERCENTILE = 99.0  # robust "farthest point" (single noisy pixels do not count)
MAX_REACH = 0.22         # [m] points farther from the palm centre than this belong to something else
FINGER_AREA_SCALE = 0.25  # [palm radii^2] finger area margin that gives 73 % confidence


@dataclass(frozen=True)
class OpennessEstimate:
    """The open/closed decision and the feature behind it."""

    is_open: bool
    confidence: float  # [0.5..1]
    reach: float       # [m] farthest hand point (not forearm) from the palm surface point, towards the fingers
    finger_area: float = 0.0  # [palm radii^2] area of the parts thinner than a palm (fingers) near the hand
    cut: bool = False  # the hand meets the image border: the reach may miss fingers out of view


def _logistic_confidence(margin: float) -> float:
    """[0.5..1] confidence of a decision ``margin`` scale units from its threshold."""
    return float(1.0 / (1.0 + np.exp(-abs(margin))))


def classify_openness(parts: HandParts, pose: PalmPose, intrinsics: CameraIntrinsics,
                      cfg: DetectorConfig) -> OpennessEstimate:
    """Open when the hand reaches farther than ``cfg.open_reach`` [m] from the palm centre on the fingers' side
    (extended fingers: ~0.14 m; a fist: ~0.06 m), in 3-D so that a tilted hand is not foreshortened; the
    confidence grows logistically with the distance from that threshold (``cfg.open_reach_scale`` [m]). A long
    reach without fingers, less than ``cfg.open_finger_area`` palm radii^2 of thin parts (an open hand shows
    ~4), is a fist seen from a palm centre placed on its forearm.

    On a hand that meets the image border, neither a short reach nor missing fingers tell (they may be out of
    view): then the palm decides, open when its plane fit residual is below ``cfg.open_plane_rms`` [m] (a flat
    palm; the front of a fist is the curled fingers)."""
    hand = parts.mask & ~parts.forearm
    points = hand_points(parts, hand, intrinsics, MAX_POINTS)
    offsets = points - pose.surface_point
    if pose.direction_cue != "none":
        offsets = offsets[offsets @ pose.finger_axis >= 0.0]
    distances = np.linalg.norm(offsets, axis=1)
    distances = distances[distances <= MAX_REACH]
    k = int(REACH_PERCENTILE / 100.0 * (distances.size - 1))
    reach = float(np.partition(distances, k)[k]) if distances.size else 0.0
    margin = (reach - cfg.open_reach) / cfg.open_reach_scale
    finger_area = float(np.count_nonzero(parts.fingers)) * (parts.step / parts.palm_radius) ** 2
    fingers = (finger_area - cfg.open_finger_area) / FINGER_AREA_SCALE
    if margin > 0 and fingers > 0:
        return OpennessEstimate(is_open=True, confidence=_logistic_confidence(margin), reach=reach,
                                finger_area=finger_area)
    if any(image_border_sides(parts.origin, parts.step, hand & (parts.radial <= cfg.hand_reach_ratio),
                              intrinsics.width, intrinsics.height)):
        flatness = (cfg.open_plane_rms - pose.plane_rms) / cfg.open_plane_rms_scale
        return OpennessEstimate(is_open=bool(flatness > 0), confidence=_logistic_confidence(flatness), reach=reach,
                                finger_area=finger_area, cut=True)
    return OpennessEstimate(is_open=False, reach=reach, finger_area=finger_area,
                            confidence=_logistic_confidence(fingers if margin > 0 else margin))
