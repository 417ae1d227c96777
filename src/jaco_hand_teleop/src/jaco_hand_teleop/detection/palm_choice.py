"""The palm's place on a hand + arm silhouette: a scored choice among the silhouette's width maxima."""
from dataclasses import dataclass
from typing import List, Tuple

import cv2
import numpy as np

from jaco_hand_teleop.detection.arm_direction import DOWN
from jaco_hand_teleop.detection.detector_config import DetectorConfig

PEAK_KERNEL = np.ones((3, 3), np.uint8)
PEAK_SPACING = 0.5   # [own radii] a width maximum this close to a wider one is the same hypothesis
MAX_PEAKS = 40       # widest local maxima considered before spacing them out
PRIOR_WIDTH_SHARE = 0.9  # places this nearly as wide as the widest near the top count as widest


def heights(shape: Tuple[int, int], arm_direction: Tuple[float, float]) -> np.ndarray:
    """[px] how far each pixel of an image of ``shape`` lies away from the arm: minus its coordinate along
    ``arm_direction`` (unit (row, col), palm -> arm); with the arm below (DOWN) this is minus the row."""
    rows, cols = np.ogrid[:shape[0], :shape[1]]
    if tuple(arm_direction) == DOWN:
        return np.broadcast_to(-rows.astype(np.float64), shape)
    return -(rows * arm_direction[0] + cols * arm_direction[1])


def top_of_hand(radius: np.ndarray, metres_per_px: np.ndarray, cfg: DetectorConfig,
                arm_direction: Tuple[float, float] = DOWN) -> Tuple[int, int]:
    """(row, col) of the arm prior's palm: unless ``cfg.arm_prior`` is "none", the widest point within
    ``cfg.palm_search_radius`` of the part thicker than ``cfg.thick_radius`` farthest from the arm (fingers are
    thinner, so that is the tip of the palm or fist), the arm leaving along ``arm_direction`` (unit (row, col):
    found from the silhouette, or straight down with "below"); with "none" the widest point of the object."""
    if cfg.arm_prior != "none":
        height = heights(radius.shape, arm_direction)
        thick = radius >= cfg.thick_radius
        if thick.any():
            tip_height = float(height[thick].max())
            tip = np.nonzero(thick & (height == tip_height))
            k = int(np.argmax(radius[tip]))
            top, top_col = int(tip[0][k]), int(tip[1][k])
            reach = cfg.palm_search_radius / metres_per_px[top, top_col]
            rows, cols = np.ogrid[:radius.shape[0], :radius.shape[1]]
            near_top = np.where(((rows - top) ** 2 + (cols - top_col) ** 2 <= reach * reach)
                                & (height <= tip_height), radius, 0)
            wide = near_top >= PRIOR_WIDTH_SHARE * near_top.max()
            highest = float(height[wide].max())  # the highest of the widest places: a fist is no wider than its
            place = np.nonzero(wide & (height == highest))  # forearm
            k = int(np.argmax(near_top[place]))
            return int(place[0][k]), int(place[1][k])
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
    cues: np.ndarray  # N x 3: (1 if the arm prior's pick else 0, [m] behind the nearest point, [m] below the top,
                      # "below" meaning towards the arm)
    radii: np.ndarray  # [px] inscribed radius at each hypothesis


def palm_hypotheses(radius: np.ndarray, metres_per_px: np.ndarray, depth: np.ndarray, cfg: DetectorConfig,
                    arm_direction: Tuple[float, float] = DOWN) -> PalmHypotheses:
    """The width maxima of a hand + arm silhouette and the arm prior's pick (:func:`top_of_hand`), given each
    pixel's inscribed ``radius`` [m], size ``metres_per_px`` [m] and ``depth`` [m] (0 outside), the arm leaving
    along ``arm_direction`` (unit (row, col)). Radii are compared in metres, not pixels (a forearm pointing at the
    camera is wider in pixels only because it is nearer)."""
    prior = top_of_hand(radius, metres_per_px, cfg, arm_direction)
    peaks = width_maxima(radius, metres_per_px, cfg.min_palm_radius)
    if prior not in peaks:
        peaks.append(prior)
    rows, cols = np.array(peaks).T
    height = heights(radius.shape, arm_direction)
    top = float(height[radius > 0].max()) if (radius > 0).any() else 0.0
    cues = np.empty((rows.size, 3))
    cues[:, 0] = (rows == prior[0]) & (cols == prior[1])
    cues[:, 1] = depth[rows, cols] - depth[depth > 0].min()
    cues[:, 2] = (top - height[rows, cols]) * metres_per_px[rows, cols]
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
