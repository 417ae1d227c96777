"""Hand candidates on the coarse depth image: objects separated at depth discontinuities, oversized ones (a hand
joined to the body through the arm) cut to depth bands behind their nearest point, kept when their area and
inscribed (palm) radius fit a hand."""
import heapq
import itertools
from dataclasses import dataclass, replace
from typing import Iterator, List, Optional, Tuple

import cv2
import numpy as np

from jaco_hand_teleop.detection.arm_direction import DOWN, arm_direction
from jaco_hand_teleop.detection.depth_image import DepthImage
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.outline_distance import outline_distance
from jaco_hand_teleop.detection.palm_choice import PalmHypotheses, palm_hypotheses, palm_peak

MIN_PIXELS = 4           # [coarse px] smaller components are noise
NEAR_PERCENTILE = 0.03   # share of a component's pixels allowed in front of its "nearest" depth
BAND_SHRINK = (1.0, 0.5, 0.25)  # depth bands tried, as fractions of hand_depth_band
GAP_KERNEL = np.ones((3, 3), np.uint8)
MAX_HOLE = 0.0003         # [m^2] largest hole inside a hand that is filled (cuts between curled fingers)
BORDER_PAD = 16          # [coarse px] how far a silhouette cut by the image border is taken to go on


@dataclass(frozen=True)
class HandCandidate:
    """One object that may be the hand, in coarse-image coordinates."""

    box: Tuple[int, int, int, int]  # (row0, col0, row1, col1) [coarse px], end exclusive
    mask: np.ndarray                # bool, the object inside ``box``
    near: float                     # [m] depth of its nearest part (robust)
    far: float                      # [m] depth of its farthest part
    area: float                     # [m^2] visible area
    palm_radius: float              # [m] inscribed radius of the palm (coarse estimate)
    radius_px: float                # [coarse px] the same radius in pixels
    centre: Tuple[int, int]         # (row, col) [coarse px] of the palm's inscribed disc
    hypotheses: PalmHypotheses      # where else the palm could be (rows, cols [coarse px] in the image)
    arm_direction: Tuple[float, float] = DOWN  # unit (row, col) from the palm towards the arm


def split_at_depth_jumps(depth: np.ndarray, jump_base: float, jump_per_m2: float) -> np.ndarray:
    """Pixels with a reading that are not on the far side of a depth jump (bool mask).

    A jump between 4-neighbours exceeds ``jump_base`` + ``jump_per_m2`` * z^2 [m]; only the farther pixel is
    removed, so the nearer object (the hand) keeps its outline and 4-connected components stop at the jump."""
    valid = depth > 0
    keep = valid.copy()
    for axis in (0, 1):
        a = depth[:-1, :] if axis == 0 else depth[:, :-1]
        b = depth[1:, :] if axis == 0 else depth[:, 1:]
        both = (a > 0) & (b > 0)
        near = np.minimum(a, b)
        step = b - a
        jump = both & (np.abs(step) > jump_base + jump_per_m2 * near * near)
        if axis == 0:
            keep[1:, :] &= ~(jump & (step > 0))
            keep[:-1, :] &= ~(jump & (step < 0))
        else:
            keep[:, 1:] &= ~(jump & (step > 0))
            keep[:, :-1] &= ~(jump & (step < 0))
    return keep


def fill_gaps(mask: np.ndarray, max_pixels: float) -> np.ndarray:
    """``mask`` with its enclosed holes of at most ``max_pixels`` [px] filled (bool): the cuts and missing
    readings that depth jumps inside an object (curled fingers, a thumb over the fist) leave. Gaps between
    fingers are open to the outside and the room seen between arm and body is larger: both stay open."""
    outside = cv2.copyMakeBorder((~mask).view(np.uint8), 1, 1, 1, 1, cv2.BORDER_CONSTANT, value=1)
    count, labels, stats, _ = cv2.connectedComponentsWithStats(outside, connectivity=4)
    small = stats[:, cv2.CC_STAT_AREA] <= max_pixels
    small[labels[0, 0]] = False
    return mask | small[labels[1:-1, 1:-1]]


class _Evaluator:
    """Measures components of one coarse depth window against the hand's size limits."""

    def __init__(self, depth: np.ndarray, offset: Tuple[int, int], shape: Tuple[int, int], step: int,
                 fx: float, fy: float, cfg: DetectorConfig):
        self.depth, self.offset, self.shape, self.cfg = depth, offset, shape, cfg
        self.area_scale = step * step / (fx * fy)   # [m^2 per coarse px per m^2 of depth]
        self.length_scale = step / np.sqrt(fx * fy)  # [m per coarse px per m of depth]

    def components(self, mask: np.ndarray, box: Tuple[int, int, int, int]) -> List[Tuple[tuple, np.ndarray]]:
        """The 4-connected components of ``mask`` (inside ``box`` of the window) as (box, sub-mask)."""
        count, labels, stats, _ = cv2.connectedComponentsWithStats(mask.view(np.uint8), connectivity=4)
        found = []
        for label in np.nonzero(stats[1:, cv2.CC_STAT_AREA] >= MIN_PIXELS)[0] + 1:
            x, y, w, h = (int(v) for v in stats[label, :4])
            sub = labels[y:y + h, x:x + w] == label
            found.append(((box[0] + y, box[1] + x, box[0] + y + h, box[1] + x + w), sub))
        return found

    def free_outline(self, box: Tuple[int, int, int, int], sub: np.ndarray) -> float:
        """[0..1] share of the pixels just outside the object that are holes or behind it by a depth jump (an
        object in front of the scene, not a piece cut out of a surface)."""
        r0, c0 = max(box[0] - 1, 0), max(box[1] - 1, 0)
        r1, c1 = min(box[2] + 1, self.depth.shape[0]), min(box[3] + 1, self.depth.shape[1])
        depth = self.depth[r0:r1, c0:c1]
        inside = np.zeros(depth.shape, np.float32)
        inside[box[0] - r0:box[0] - r0 + sub.shape[0], box[1] - c0:box[1] - c0 + sub.shape[1]] = sub
        neighbour = cv2.dilate(np.where(inside > 0, depth, 0).astype(np.float32), np.ones((3, 3), np.uint8))
        ring = (inside == 0) & (neighbour > 0)
        if not ring.any():
            return 1.0
        outside, near = depth[ring], neighbour[ring]
        free = (outside == 0) | (outside > near + self.cfg.jump_base + self.cfg.jump_per_m2 * near * near)
        return float(np.count_nonzero(free)) / outside.size

    def measure(self, box: Tuple[int, int, int, int], sub: np.ndarray) -> Optional[Tuple[float, float, float]]:
        """(area [m^2], near [m], nearest reading [m]) of a component, or None when it is too small or too far
        to be the hand (the cheap tests, before any shape is looked at)."""
        z = self.depth[box[0]:box[2], box[1]:box[3]][sub]
        area = float(np.dot(z, z)) * self.area_scale
        if area < self.cfg.min_hand_area:
            return None
        k = int(NEAR_PERCENTILE * (z.size - 1))
        near = float(np.partition(z, k)[k])
        if near > self.cfg.max_hand_distance:
            return None
        return area, near, float(z.min())

    def bands(self, box: Tuple[int, int, int, int], sub: np.ndarray, near: float) -> List[HandCandidate]:
        """Candidates of an oversized component (a hand joined to the body through the arm): its parts within
        a depth band behind its ``near`` [m] point, the band narrowed until one of them fits a hand."""
        depth = self.depth[box[0]:box[2], box[1]:box[3]]
        for fraction in BAND_SHRINK:
            band = sub & (depth <= near + fraction * self.cfg.hand_depth_band)
            found = []
            for part_box, part in self.components(band, box):
                measured = self.measure(part_box, part)
                if measured is not None and measured[0] <= self.cfg.max_hand_area:
                    found.extend(c for c in [self.shape_candidate(part_box, part, *measured[:2], True)]
                                 if c is not None)
            if found:
                return found
        return []

    def shape_candidate(self, box: Tuple[int, int, int, int], sub: np.ndarray, area: float, near: float,
                        banded: bool = False) -> Optional[HandCandidate]:
        """The component as a candidate if it stands free of the scene and its palm radius fits a hand;
        ``banded``: it is a depth band of a larger object (a hand joined to a body in view)."""
        wr0, wc0 = self.offset
        touches = (box[0] + wr0 == 0, box[1] + wc0 == 0, box[2] + wr0 == self.shape[0],
                   box[3] + wc0 == self.shape[1])
        if self.free_outline(box, sub) < self.cfg.min_free_outline:
            return None
        depth = self.depth[box[0]:box[2], box[1]:box[3]]
        z = depth[sub]
        closed = fill_gaps(sub, MAX_HOLE / (self.length_scale * float(np.median(z))) ** 2)
        dist = outline_distance(closed, touches, BORDER_PAD)
        surface = np.where(closed, cv2.dilate(np.where(sub, depth, 0), GAP_KERNEL), 0)
        metres_per_px = surface * np.float32(self.length_scale)
        radius_m = dist * metres_per_px
        # the arm of a hand joined to a body in view goes down to it; a free one enters from the image border
        widest = divmod(int(np.argmax(np.where(radius_m <= self.cfg.max_palm_radius, radius_m, 0))), sub.shape[1])
        arm = arm_direction(sub, touches, widest) if self.cfg.arm_prior == "silhouette" and not banded else DOWN
        local = palm_hypotheses(radius_m, metres_per_px, surface, self.cfg, arm)
        row, col = palm_peak(local, self.cfg)
        radius = float(radius_m[row, col])
        if not self.cfg.min_palm_radius <= radius <= self.cfg.max_palm_radius:
            return None
        full_box = (box[0] + wr0, box[1] + wc0, box[2] + wr0, box[3] + wc0)
        hypotheses = replace(local, rows=local.rows + full_box[0], cols=local.cols + full_box[1])
        return HandCandidate(box=full_box, mask=sub, near=near, far=float(z.max()), area=area,
                             palm_radius=radius, radius_px=float(dist[row, col]),
                             centre=(full_box[0] + int(row), full_box[1] + int(col)), hypotheses=hypotheses,
                             arm_direction=arm)


def find_candidates(image: DepthImage, fx: float, fy: float, cfg: DetectorConfig,
                    window: Optional[Tuple[int, int, int, int]] = None,
                    depth_range: Optional[Tuple[float, float]] = None) -> Iterator[HandCandidate]:
    """Hand candidates, nearest first, in the coarse ``window`` (row0, col0, row1, col1) [coarse px; default the
    whole image] restricted to ``depth_range`` (near, far) [m]; ``fx``, ``fy`` are the focal lengths [px].

    Lazy: a component's shape is only examined when every nearer candidate has been taken, so a caller that
    stops at the first hand pays for nothing behind it. An oversized component waits under its nearest reading
    (no part of it can be nearer) and is cut into depth bands when its turn comes."""
    shape = image.coarse.shape
    r0, c0, r1, c1 = window if window is not None else (0, 0, shape[0], shape[1])
    if r1 <= r0 or c1 <= c0:
        return  # an empty window (a track predicted beyond the image) holds no candidate
    depth = image.coarse[r0:r1, c0:c1]
    if depth_range is not None:
        depth = np.where((depth >= depth_range[0]) & (depth <= depth_range[1]), depth, np.float32(0))
    keep = split_at_depth_jumps(depth, cfg.jump_base, cfg.jump_per_m2)
    evaluator = _Evaluator(depth, (r0, c0), shape, image.step, fx, fy, cfg)
    queue = []  # (depth key [m], tie-break, kind, payload)
    order = itertools.count()
    for box, sub in evaluator.components(keep, (0, 0, depth.shape[0], depth.shape[1])):
        measured = evaluator.measure(box, sub)
        if measured is None:
            continue
        area, near, nearest = measured
        if area > cfg.max_hand_area:
            heapq.heappush(queue, (nearest, next(order), "oversized", (box, sub, near)))
        else:
            heapq.heappush(queue, (near, next(order), "component", (box, sub, area, near)))
    while queue:
        _, _, kind, payload = heapq.heappop(queue)
        if kind == "oversized":
            for candidate in evaluator.bands(*payload):
                heapq.heappush(queue, (candidate.near, next(order), "candidate", candidate))
        elif kind == "component":
            candidate = evaluator.shape_candidate(*payload)
            if candidate is not None:
                yield candidate
        else:
            yield payload
