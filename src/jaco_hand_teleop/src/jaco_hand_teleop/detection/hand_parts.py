"""The hand candidate at full resolution, split into palm disc, fingers and forearm by their thickness."""
from dataclasses import dataclass
from typing import Optional, Tuple

import cv2
import numpy as np

from jaco_hand_teleop.detection.candidate_segmentation import MAX_HOLE, HandCandidate, fill_gaps
from jaco_hand_teleop.detection.depth_image import DepthImage
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.outline_distance import outline_distance

BORDER_PAD = 64        # [image px] how far a silhouette cut by the image border is taken to go on
CENTRE_RIDGE = 0.95    # pixels within this fraction of the largest palm radius average into the centre
CENTRE_SEARCH = 1.0    # [palm radii] the full-resolution centre is looked for this far from the coarse one
CLIMB_STEPS = 3        # searches, each around the last centre, while the centre moves
SLAB_WIDTH = 0.8       # a hand stays this fraction as wide as its widest place from the fingers to the palm
SLAB_REACH = 3.0       # [palm radii] how far towards the forearm the palm is looked for
SLAB_MIN_SHIFT = 1.0   # [palm radii] nearer wide places are the same palm
SLAB_SIDE = 0.5        # [palm radii] the walk follows the widest place this far to either side
SLAB_BACK = 0.5        # [palm radii] palm centre before the walk's last wide place
SLAB_MIN_TIPS = 0.3    # [palm radii^2] thin area beyond the centre that shows fingertips
SURFACE_DISC = 0.5     # [palm radii] disc whose median depth is the palm surface depth
NO_DEPTH = 1e3          # [m] stands for "no coarse neighbour" when looking for the nearest one
PALM_SAMPLES = 16      # [crop px] the crop is sampled so that the palm radius spans at least this many pixels


@dataclass(frozen=True)
class HandParts:
    """The hand in a crop of the depth image, sampled every ``step`` image pixels (1 = full resolution);
    pixel coordinates are (row, col) in the crop unless said otherwise."""

    origin: Tuple[int, int]   # (row, col) [image px] of the crop's corner in the image
    step: int                 # [image px] between neighbouring crop pixels
    depth: np.ndarray         # float32 [m], 0 = no reading
    mask: np.ndarray          # bool: the hand (and any visible forearm)
    distance: np.ndarray      # float32 [crop px] to the outline
    centre: Tuple[float, float]  # (row, col) [crop px] palm centre: centre of the largest inscribed disc
    palm_radius: float        # [image px] radius of that disc
    surface_depth: float      # [m] depth of the palm surface at the centre
    fingers: np.ndarray       # bool: parts thinner than finger_width_ratio * palm_radius near the palm
    forearm: np.ndarray       # bool: thick parts farther than forearm_distance_ratio * palm_radius
    radial: np.ndarray        # float32 [palm radii] distance of each pixel from the centre
    arm_direction: Tuple[float, float] = (1.0, 0.0)  # unit (row, col): the candidate's, palm -> arm

    def palm_radius_m(self, focal: float) -> float:
        """[m] the palm radius at the palm surface's depth, for a camera of focal length ``focal`` [px]."""
        return self.palm_radius * self.surface_depth / focal

    def image_pixels(self, rows, cols):
        """(u, v) [image px] of crop pixels (``rows``, ``cols``) [crop px]."""
        return self.origin[1] + self.step * cols, self.origin[0] + self.step * rows


def image_border_sides(origin: Tuple[int, int], step: int, select: np.ndarray, width: int,
                       height: int) -> Tuple[bool, bool, bool, bool]:
    """(top, left, bottom, right): whether ``select`` (bool, a crop whose corner is the image pixel ``origin``
    (row, col), sampled every ``step`` image px) has a pixel on that border of the ``width`` x ``height`` image."""
    last_row, last_col = origin[0] + step * (select.shape[0] - 1), origin[1] + step * (select.shape[1] - 1)
    return (bool(origin[0] == 0 and select[0].any()), bool(origin[1] == 0 and select[:, 0].any()),
            bool(last_row + step >= height and select[-1].any()),
            bool(last_col + step >= width and select[:, -1].any()))


def _candidate_mask(image: DepthImage, candidate: HandCandidate, crop: Tuple[int, int, int, int], step: int,
                    depth: np.ndarray, cfg: DetectorConfig) -> np.ndarray:
    """Crop pixels of the candidate (sampled every ``step`` image px from the corner of the image ``crop``):
    within one coarse pixel of the candidate and, up to the jump tolerance, inside the depth range of the
    candidate's coarse pixels there."""
    s = image.step
    box = candidate.box
    coarse = np.where(candidate.mask, image.coarse[box[0]:box[2], box[1]:box[3]], 0).astype(np.float32)
    coarse = cv2.copyMakeBorder(coarse, 1, 1, 1, 1, cv2.BORDER_CONSTANT, value=0)  # outside the candidate
    rows = (crop[0] + step * np.arange(depth.shape[0])) // s - box[0] + 1
    cols = (crop[1] + step * np.arange(depth.shape[1])) // s - box[1] + 1
    reference = coarse.take(np.clip(rows, 0, coarse.shape[0] - 1), axis=0).take(
        np.clip(cols, 0, coarse.shape[1] - 1), axis=1)
    reach = -(-s // step)  # one coarse pixel [crop px], rounded up
    kernel = np.ones((2 * reach + 1, 2 * reach + 1), np.uint8)
    farthest = cv2.dilate(reference, kernel)
    nearest = cv2.erode(np.where(reference > 0, reference, np.float32(NO_DEPTH)), kernel)
    tolerance = cfg.jump_base + cfg.jump_per_m2 * farthest * farthest
    return (depth > 0) & (farthest > 0) & (depth >= nearest - tolerance) & (depth <= farthest + tolerance)


def _thick_parts(mask: np.ndarray, distance: np.ndarray, radius: float, cfg: DetectorConfig) -> np.ndarray:
    """The parts of ``mask`` thicker than a finger (bool): its morphological opening by a disc of
    ``cfg.finger_width_ratio`` times the palm ``radius`` [crop px]; ``distance`` is the distance to the outline."""
    core = (distance > cfg.finger_width_ratio * radius).view(np.uint8)
    return mask & (cv2.distanceTransform(1 - core, cv2.DIST_L2, 3) <= cfg.finger_width_ratio * radius)


def _arm_direction(mask: np.ndarray, distance: np.ndarray, centre: Tuple[float, float], radius: float,
                   prior: Tuple[float, float], cfg: DetectorConfig) -> Optional[np.ndarray]:
    """Unit (row, col) direction from ``centre`` [crop px] to the forearm: the mean of the thick parts
    (thicker than fingers) beyond ``cfg.forearm_distance_ratio`` palm radii, only on the side of the candidate's
    arm direction ``prior`` (unit (row, col)) unless the arm prior is "none" (fingers held together are as thick
    as the arm; ``prior`` itself when there are none in the crop); None without the prior when there are none."""
    grid_r, grid_c = np.ogrid[:mask.shape[0], :mask.shape[1]]
    rows, cols = grid_r - centre[0], grid_c - centre[1]
    arm = mask & (distance > cfg.finger_width_ratio * radius) \
        & (rows ** 2 + cols ** 2 > (cfg.forearm_distance_ratio * radius) ** 2)
    if cfg.arm_prior != "none":
        arm &= rows * prior[0] + cols * prior[1] > 0
    moments = cv2.moments(arm.view(np.uint8), binaryImage=True)
    if moments["m00"] == 0:
        return np.array(prior, float) if cfg.arm_prior != "none" else None
    direction = np.array([moments["m01"] / moments["m00"] - centre[0], moments["m10"] / moments["m00"] - centre[1]])
    norm = np.linalg.norm(direction)
    return direction / norm if norm > 1e-9 else None


def _palm_towards_forearm(direction: Optional[np.ndarray], thin: np.ndarray, depth: np.ndarray,
                          width: np.ndarray, best: float, centre: Tuple[float, float], radius: float,
                          cfg: DetectorConfig) -> Tuple[float, float]:
    """The palm centre [crop px] of a flat hand with the fingers together: palm and fingers are then one slab
    as wide as the palm, so the widest place found may be on the fingers. Walking from ``centre`` along the
    forearm's ``direction`` (unit, rows/cols; None: no walk), the slab stays at least SLAB_WIDTH times as wide
    as the widest (``best``) up to its palm end, while from a real palm centre the width drops at the wrist
    within about a palm radius. The walk's last wide place, less
    SLAB_BACK radii, is the palm centre when it is more than SLAB_MIN_SHIFT radii away; else ``centre`` stays.
    Only with fingertips (``thin`` parts) beyond ``centre`` (a fist's forearm may be as wide as the fist), and
    the walk stops at a depth jump in ``depth`` [m] (onto the body behind the hand)."""
    if direction is None:
        return centre
    grid_r, grid_c = np.ogrid[:thin.shape[0], :thin.shape[1]]
    rows, cols = grid_r - centre[0], grid_c - centre[1]
    tips = thin & (rows * direction[0] + cols * direction[1] < 0) \
        & (rows ** 2 + cols ** 2 <= (SLAB_REACH * radius) ** 2)
    if np.count_nonzero(tips) < SLAB_MIN_TIPS * radius * radius:
        return centre  # no fingertips beyond: a fist, whose forearm may be as wide
    across = np.array([-direction[1], direction[0]])
    side = np.arange(-int(SLAB_SIDE * radius), int(SLAB_SIDE * radius) + 1)
    steps = np.arange(1.0, SLAB_REACH * radius, 1.0)  # [crop px] along the walk
    if steps.size == 0:
        return centre
    rows = np.round(centre[0] + steps[:, None] * direction[0] + side * across[0]).astype(int)
    cols = np.round(centre[1] + steps[:, None] * direction[1] + side * across[1]).astype(int)
    inside = (rows >= 0) & (rows < width.shape[0]) & (cols >= 0) & (cols < width.shape[1])
    rows, cols = np.clip(rows, 0, width.shape[0] - 1), np.clip(cols, 0, width.shape[1] - 1)
    values = np.where(inside, width[rows, cols], -np.inf)
    widest = np.argmax(values, axis=1)  # the widest place across each step
    index = np.arange(steps.size)
    z = depth[rows[index, widest], cols[index, widest]].astype(np.float64)
    z_before = np.concatenate(([float(depth[int(round(centre[0])), int(round(centre[1]))])], z[:-1]))
    stop = ~inside.any(axis=1) | (values[index, widest] < SLAB_WIDTH * best) \
        | (np.abs(z - z_before) > cfg.jump_base + cfg.jump_per_m2 * z_before * z_before)  # a jump: the body
    walked = int(np.argmax(stop)) if stop.any() else steps.size
    if walked == 0 or steps[walked - 1] < SLAB_MIN_SHIFT * radius:
        return centre
    t = steps[walked - 1] - SLAB_BACK * radius  # the walk ends at the wrist side of the palm: its centre is back
    return centre[0] + t * direction[0], centre[1] + t * direction[1]


def extract_hand_parts(image: DepthImage, candidate: HandCandidate, focal: float,
                       cfg: DetectorConfig) -> Optional[HandParts]:
    """The candidate's :class:`HandParts`, or None when nothing of it is left in the crop. The crop is sampled
    every 1..coarse step image pixels, so that the palm radius spans about PALM_SAMPLES crop pixels."""
    s = image.step
    height, width = image.depth_mm.shape
    radius = candidate.radius_px * s
    step = int(np.clip(radius // PALM_SAMPLES, 1, s))
    half = int(cfg.hand_reach_ratio * radius) + 2 * s
    row, col = candidate.centre[0] * s, candidate.centre[1] * s
    crop = (max(candidate.box[0] * s - s, row - half, 0), max(candidate.box[1] * s - s, col - half, 0),
            min(candidate.box[2] * s + s, row + half, height), min(candidate.box[3] * s + s, col + half, width))
    depth = image.depth_mm[crop[0]:crop[2]:step, crop[1]:crop[3]:step].astype(np.float32) * np.float32(0.001)
    depth[(depth < cfg.min_range) | (depth > cfg.max_range)] = 0.0
    mask = _candidate_mask(image, candidate, crop, step, depth, cfg)
    if not mask.any():
        return None
    radius /= step
    mask = fill_gaps(mask, MAX_HOLE * (radius / candidate.palm_radius) ** 2)
    open_sides = image_border_sides((crop[0], crop[1]), step, mask, width, height)
    distance = outline_distance(mask, open_sides, BORDER_PAD // step)
    grid_r, grid_c = np.ogrid[:mask.shape[0], :mask.shape[1]]
    centre, reach = ((row - crop[0]) / step, (col - crop[1]) / step), CENTRE_SEARCH * radius + s / step
    width = np.where(mask, distance * depth, 0)  # [px * m]: compared in metres, not pixels
    too_wide = cfg.max_palm_radius * focal / step  # [px * m]: wider than any palm (the body behind the hand)
    for _ in range(CLIMB_STEPS):  # to the widest place near the coarse pick, then on while it widens
        r0, c0 = max(int(centre[0] - reach), 0), max(int(centre[1] - reach), 0)
        r1, c1 = int(centre[0] + reach) + 2, int(centre[1] + reach) + 2
        window = width[r0:r1, c0:c1]
        near = (grid_r[r0:r1] - centre[0]) ** 2 + (grid_c[:, c0:c1] - centre[1]) ** 2 <= reach * reach
        peak = np.where(near & (window <= too_wide), window, 0)
        best = float(peak.max()) if peak.size else 0.0
        if best <= 0:
            return None
        rows, cols = np.nonzero(peak >= CENTRE_RIDGE * best)
        rows, cols = rows + r0, cols + c0
        moved = np.hypot(rows.mean() - centre[0], cols.mean() - centre[1])
        centre = (float(rows.mean()), float(cols.mean()))
        radius = float(distance[int(round(centre[0])), int(round(centre[1]))])
        if radius <= 0:
            return None
        reach = CENTRE_SEARCH * radius
        if moved < 1.0:
            break
    opened = _thick_parts(mask, distance, radius, cfg)
    direction = _arm_direction(mask, distance, centre, radius, candidate.arm_direction, cfg)
    walked = _palm_towards_forearm(direction, mask & ~opened, depth, width, best, centre, radius, cfg)
    if walked != centre:
        centre = walked
        radius = float(distance[int(round(centre[0])), int(round(centre[1]))])
        if radius <= 0:
            return None
        opened = _thick_parts(mask, distance, radius, cfg)
        direction = _arm_direction(mask, distance, centre, radius, candidate.arm_direction, cfg)
    radial = np.sqrt((grid_r - centre[0]) ** 2 + (grid_c - centre[1]) ** 2).astype(np.float32) / radius
    surface = depth[(radial <= SURFACE_DISC) & mask & (depth > 0)]
    if surface.size == 0:
        return None
    fingers = mask & ~opened & (radial <= cfg.hand_reach_ratio)
    forearm = opened & (radial > cfg.forearm_distance_ratio)
    if direction is not None:  # only on the forearm's side: fingers held together are as thick
        forearm &= (grid_r - centre[0]) * direction[0] + (grid_c - centre[1]) * direction[1] > 0
    return HandParts(origin=(crop[0], crop[1]), step=step, depth=depth, mask=mask, distance=distance,
                     centre=centre, palm_radius=radius * step, surface_depth=float(np.median(surface)), fingers=fingers,
                     forearm=forearm, radial=radial, arm_direction=candidate.arm_direction)
