"""The palm's place on a hand + arm silhouette: a scored choice among the silhouette's width maxima."""
from dataclasses import dataclass
from typing import List, Tuple

import cv2
import numpy as np

from jaco_hand_teleop.detection.detector_config import DetectorConfig

PEAK_KERNEL = np.ones((3, 3), np.uint8)
PEAK_SPACING = 0.5   # [own radii] a width maximum this close to a wider one is the same hypothesis
MAX_PEAKS = 40       # widest local maxima considered before spacing them out
PRIOR_WIDTH_SHARE = 0.9  # places this nearly as wide as the widest near the top count as widest


def top_of_hand(radius: np.ndarray, metres_per_px: np.ndarray, cfg: DetectorConfig) -> Tuple[int, int]:
    """(row, col) of the arm prior's palm: with ``cfg.arm_prior`` "below" (the arm leaves the raised hand
    downwards in the image) the widest point within ``cfg.palm_search_radius`` of the topmost part thicker than
    ``cfg.thick_radius`` (fingers are thinner, so that is the top of the palm or fist); with "none" the widest
    point of the whole object."""
    if cfg.arm_prior == "below":
        thick_rows = np.nonzero((radius >= cfg.thick_radius).any(axis=1))[0]
        if thick_rows.size:
            top = int(thick_rows[0])
            top_col = int(np.argmax(radius[top]))
            reach = cfg.palm_search_radius / metres_per_px[top, top_col]
            below = radius[top:top + int(reach) + 1]  # rows above the top are thinner: they never win
            rows, cols = np.ogrid[:below.shape[0], :below.shape[1]]
            near_top = np.where(rows ** 2 + (cols - top_col) ** 2 <= reach * reach, below, 0)
            wide_rows = np.nonzero((near_top >= PRIOR_WIDTH_SHARE * near_top.max()).any(axis=1))[0]
            row = int(wide_rows[0])  # the highest of the widest places: a fist is no wider than its forearm
            return top + row, int(np.argmax(near_top[row]))
    return divmod(int(np.argmax(radius)), radius.shape[1])


def width_maxima(radius: np.ndarray, metres_per_px: np.ndarray, min_radius: float) -> List[Tuple[int, int]]:
    """(row, col) of the local maxima of the inscribed ``radius`` [m] that reach ``min_radius`` [m], widest
    first, each at least PEAK_SPACING of its radius from a wider one."""
    peaks = (radius >= min_radius) & (radius >= cv2.dilate(radius, PEAK_KERNEL))
    rows, cols = np.nonzero(peaks)
    order = np.argsort(-radius[rows, cols], kind="stable")[:MAX_PEAKS]
    rows, cols = rows[order], cols[order]
    spacings = (PEAK_SPACING * radius[rows, cols] / metres_per_px[rows, cols]) ** 2
    kept: List[Tuple[int, int]] = []
    for row, col, spacing in zip(rows.tolist(), cols.tolist(), spacings.tolist()):  # plain numbers: faster
        if all((row - r) ** 2 + (col - c) ** 2 > spacing for r, c in kept):
            kept.append((row, col))
    return kept


@dataclass(frozen=True)
class PalmHypotheses:
    """Places the palm may be at on one silhouette, with the cues that score them."""

    rows: np.ndarray  # [px] of each hypothesis (int)
    cols: np.ndarray  # [px]
    cues: np.ndarray  # N x 3: (1 if the arm prior's pick else 0, [m] behind the nearest point, [m] below the top)
    radii: np.ndarray  # [px] inscribed radius at each hypothesis


def palm_hypotheses(radius: np.ndarray, metres_per_px: np.ndarray, depth: np.ndarray,
                    cfg: DetectorConfig) -> PalmHypotheses:
    """The width maxima of a hand + arm silhouette and the arm prior's pick (:func:`top_of_hand`), given each
    pixel's inscribed ``radius`` [m], size ``metres_per_px`` [m] and ``depth`` [m] (0 outside). Radii are compared
    in metres, not pixels (a forearm pointing at the camera is wider in pixels only because it is nearer)."""
    prior = top_of_hand(radius, metres_per_px, cfg)
    peaks = width_maxima(radius, metres_per_px, cfg.min_palm_radius)
    if prior not in peaks:
        peaks.append(prior)
    rows, cols = np.array(peaks).T
    top = int(np.argmax(radius.any(axis=1)))  # radius >= 0
    cues = np.empty((rows.size, 3))
    cues[:, 0] = (rows == prior[0]) & (cols == prior[1])
    cues[:, 1] = depth[rows, cols] - depth[depth > 0].min()
    cues[:, 2] = (rows - top) * metres_per_px[rows, cols]
    return PalmHypotheses(rows=rows, cols=cols, cues=cues, radii=radius[rows, cols] / metres_per_px[rows, cols])


def choice_weights(cfg: DetectorConfig) -> np.ndarray:
    """Score per unit of each cue of :class:`PalmHypotheses` (the hand is the raised, nearest end of the arm)."""
    return np.array([cfg.palm_choice_prior, -cfg.palm_choice_depth, -cfg.palm_choice_height])


def palm_peak(hypotheses: PalmHypotheses, cfg: DetectorConfig) -> Tuple[int, int]:
    """(row, col) of the best scored hypothesis: ``cfg.palm_choice_prior`` for the arm prior's pick, minus
    ``cfg.palm_choice_depth`` per metre behind the object's nearest point and ``cfg.palm_choice_height`` per metre
    below the object's top."""
    best = int(np.argmax(hypotheses.cues @ choice_weights(cfg)))
    return int(hypotheses.rows[best]), int(hypotheses.cols[best])
