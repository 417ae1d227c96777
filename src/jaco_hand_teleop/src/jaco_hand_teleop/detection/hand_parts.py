"""The hand candidate at full resolution, split into palm disc, fingers and forearm by their thickness."""
from dataclasses import dataclass
from typing import Optional, Tuple

import cv2
import numpy as np

from jaco_hand_teleop.detection.candidate_segmentation import MAX_HOLE, HandCandidate, fill_gaps
from jaco_hand_teleop.detection.depth_image import DepthImage
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.outline_distance import outline_distance

BORDER_PAD = 64        # [px] how far a silhouette cut by the image border is taken to go on
CENTRE_RIDGE = 0.95    # pixels within this fraction of the largest palm radius average into the centre
SURFACE_DISC = 0.5     # [palm radii] disc whose median depth is the palm surface depth


@dataclass(frozen=True)
class HandParts:
    """The hand in a full-resolution crop of the depth image; pixel coordinates are (row, col) in the crop."""

    origin: Tuple[int, int]   # (row, col) [px] of the crop's corner in the image
    depth: np.ndarray         # float32 [m], 0 = no reading
    mask: np.ndarray          # bool: the hand (and any visible forearm)
    distance: np.ndarray      # float32 [px] to the outline
    centre: Tuple[float, float]  # (row, col) [px] palm centre: centre of the largest inscribed disc
    palm_radius: float        # [px] radius of that disc
    surface_depth: float      # [m] depth of the palm surface at the centre
    fingers: np.ndarray       # bool: parts thinner than finger_width_ratio * palm_radius near the palm
    forearm: np.ndarray       # bool: thick parts farther than forearm_distance_ratio * palm_radius
    radial: np.ndarray        # float32 [palm radii] distance of each pixel from the centre


def _full_resolution_mask(image: DepthImage, candidate: HandCandidate, crop: Tuple[int, int, int, int],
                          depth: np.ndarray, cfg: DetectorConfig) -> np.ndarray:
    """Full-resolution pixels of the candidate: near a coarse candidate pixel and at a depth like its."""
    s = image.step
    b0, b1, b2, b3 = (v * s for v in candidate.box)
    coarse = np.where(candidate.mask, image.coarse[candidate.box[0]:candidate.box[2],
                                                   candidate.box[1]:candidate.box[3]], 0).astype(np.float32)
    up = cv2.resize(coarse, (b3 - b1, b2 - b0), interpolation=cv2.INTER_NEAREST)
    reference = np.zeros_like(depth)
    r_lo, r_hi, c_lo, c_hi = max(crop[0], b0), min(crop[2], b2), max(crop[1], b1), min(crop[3], b3)
    reference[r_lo - crop[0]:r_hi - crop[0], c_lo - crop[1]:c_hi - crop[1]] = up[r_lo - b0:r_hi - b0,
                                                                                 c_lo - b1:c_hi - b1]
    kernel = np.ones((2 * s + 1, 2 * s + 1), np.uint8)
    reference = cv2.dilate(reference, kernel, anchor=(s, s))  # grey dilation: the farthest neighbour's depth
    tolerance = cfg.jump_base + cfg.jump_per_m2 * reference * reference
    return (depth > 0) & (reference > 0) & (np.abs(depth - reference) <= tolerance)


def extract_hand_parts(image: DepthImage, candidate: HandCandidate, cfg: DetectorConfig) -> Optional[HandParts]:
    """The candidate's :class:`HandParts`, or None when nothing of it is left at full resolution."""
    s = image.step
    height, width = image.depth_mm.shape
    radius = candidate.radius_px * s
    half = int(cfg.hand_reach_ratio * radius) + 2 * s
    row, col = candidate.centre[0] * s, candidate.centre[1] * s
    crop = (max(candidate.box[0] * s - s, row - half, 0), max(candidate.box[1] * s - s, col - half, 0),
            min(candidate.box[2] * s + s, row + half, height), min(candidate.box[3] * s + s, col + half, width))
    depth = image.depth_mm[crop[0]:crop[2], crop[1]:crop[3]].astype(np.float32) * np.float32(0.001)
    depth[(depth < cfg.min_range) | (depth > cfg.max_range)] = 0.0
    mask = _full_resolution_mask(image, candidate, crop, depth, cfg)
    if not mask.any():
        return None
    mask = fill_gaps(mask, MAX_HOLE * (radius / candidate.palm_radius) ** 2)
    open_sides = (crop[0] == 0 and mask[0].any(), crop[1] == 0 and mask[:, 0].any(),
                  crop[2] == height and mask[-1].any(), crop[3] == width and mask[:, -1].any())
    distance = outline_distance(mask, open_sides, BORDER_PAD)
    grid_r, grid_c = np.ogrid[:mask.shape[0], :mask.shape[1]]
    near_coarse = (grid_r - (row - crop[0])) ** 2 + (grid_c - (col - crop[1])) ** 2 <= (0.5 * radius + s) ** 2
    peak = np.where(near_coarse & mask, distance * depth, 0)  # [px * m]: compared in metres, not pixels
    best = float(peak.max())
    if best <= 0:
        return None
    rows, cols = np.nonzero(peak >= CENTRE_RIDGE * best)
    centre = (float(rows.mean()), float(cols.mean()))
    radius = float(distance[int(round(centre[0])), int(round(centre[1]))])
    if radius <= 0:
        return None
    radial = np.sqrt((grid_r - centre[0]) ** 2 + (grid_c - centre[1]) ** 2).astype(np.float32) / radius
    surface = depth[(radial <= SURFACE_DISC) & mask & (depth > 0)]
    if surface.size == 0:
        return None
    core = (distance > cfg.finger_width_ratio * radius).view(np.uint8)
    opened = mask & (cv2.distanceTransform(1 - core, cv2.DIST_L2, 3) <= cfg.finger_width_ratio * radius)
    fingers = mask & ~opened & (radial <= cfg.hand_reach_ratio)
    forearm = opened & (radial > cfg.forearm_distance_ratio)
    return HandParts(origin=(crop[0], crop[1]), depth=depth, mask=mask, distance=distance, centre=centre,
                     palm_radius=radius, surface_depth=float(np.median(surface)), fingers=fingers,
                     forearm=forearm, radial=radial)
