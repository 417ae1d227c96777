"""A Kinect v1-like depth sensor model: turns exact inverse depth [1/m] into what the Kinect would report [mm].

Effects: the IR projector's shadow (no reading where the projector, BASELINE to the right of the IR camera,
cannot see the surface: a band left of every foreground edge), Gaussian noise on the disparity and its
quantisation to whole 11-bit disparity counts (so the depth step grows with distance squared, see disparity.py),
no reading nearer than ``min_range`` or beyond ``max_range``, and holes at depth discontinuities.
Inverse depth is the natural input: disparity is affine in it, and 0 stands for "nothing there".
"""
import functools
from dataclasses import dataclass
from typing import Optional

import cv2
import numpy as np

from jaco_hand_teleop.camera.disparity import RAW_INVALID, RAW_OFFSET, RAW_SCALE, disparity_lut

BASELINE = 0.075   # [m] IR projector to IR camera, along +x


@dataclass(frozen=True)
class KinectNoise:
    """Parameters of the sensor model (defaults: a Kinect v1 in a living room)."""

    min_range: float = 0.4              # [m] nearer than this: no reading
    max_range: float = 4.0              # [m] farther than this: no reading
    disparity_sigma: float = 0.3        # [raw counts] std of the disparity noise before quantisation
    edge_jump: float = 0.05             # [1/m] an inverse-depth step this large within 3x3 px is an edge
    edge_hole_probability: float = 0.5  # [0..1] chance that an edge pixel reads nothing
    projector_shadow: bool = True


@functools.lru_cache(maxsize=4)
def _gaussian_bank(size: int) -> np.ndarray:
    """Three frames' worth of unit Gaussian samples (float32), drawn once with a fixed seed; each frame takes a
    random slice (drawing fresh samples would cost more than the rest of the frame)."""
    return np.random.default_rng(12345).standard_normal(3 * size, dtype=np.float32)


@functools.lru_cache(maxsize=4)
def _hole_bank(size: int, probability: float) -> np.ndarray:
    """Three frames' worth of independent booleans, True with ``probability`` (drawn once, sliced per frame)."""
    return np.random.default_rng(54321).random(3 * size, dtype=np.float32) < probability


def _random_slice(bank: np.ndarray, shape, rng: np.random.Generator) -> np.ndarray:
    size = shape[0] * shape[1]
    start = int(rng.integers(0, bank.size - size))
    return bank[start:start + size].reshape(shape)


def projector_columns(inverse_depth: np.ndarray, fx: float, first_column: int = 0,
                      baseline: float = BASELINE) -> np.ndarray:
    """Column [px] at which the projector (or a second imager), ``baseline`` [m] to the right, sees each pixel's
    surface (``first_column`` = column of [:, 0])."""
    cols = np.arange(first_column, first_column + inverse_depth.shape[1], dtype=np.float32)
    return cols - np.float32(fx * baseline) * inverse_depth


def min_from_right(proj_u: np.ndarray, right: Optional[np.ndarray] = None) -> np.ndarray:
    """Running minimum of each row from the right end (inclusive); ``right`` (one value per row) continues a
    row that goes on beyond the last column."""
    rev = proj_u[:, ::-1]
    if right is not None:
        rev = np.concatenate([right[:, None], rev], axis=1)
    out = np.minimum.accumulate(rev, axis=1)[:, ::-1]
    return out[:, :-1] if right is not None else out


def shadowed(proj_u: np.ndarray, running_min: np.ndarray) -> np.ndarray:
    """Pixels hidden from the projector: some pixel to their right maps to a smaller projector column."""
    return proj_u > running_min + np.float32(0.5)


def depth_edges(inverse_depth: np.ndarray, jump: float) -> np.ndarray:
    """Pixels whose 3x3 neighbourhood spans more than ``jump`` [1/m] of inverse depth (depth discontinuities)."""
    kernel = np.ones((3, 3), np.uint8)
    return cv2.subtract(cv2.dilate(inverse_depth, kernel), cv2.erode(inverse_depth, kernel)) > np.float32(jump)


def apply_kinect_noise(inverse_depth: np.ndarray, fx: float, rng: np.random.Generator,
                       model: KinectNoise = KinectNoise(), shadow: Optional[np.ndarray] = None,
                       edges: Optional[np.ndarray] = None) -> np.ndarray:
    """Depth [mm] (uint16, 0 = no reading) a Kinect would report for exact ``inverse_depth`` [1/m] (float32,
    0 = nothing); ``fx`` [px] is the focal length, ``rng`` draws the noise. ``shadow`` (projector shadow) and
    ``edges`` (depth_edges with model.edge_jump) are masks the caller may already know; else computed here."""
    inv = inverse_depth.astype(np.float32, copy=False)
    # raw = (inv - RAW_OFFSET) / RAW_SCALE + noise, rounded and saturated to uint16 in one OpenCV pass;
    # nothing there (inv = 0) lands beyond the last valid count and so reads 0 mm
    raw = cv2.addWeighted(inv, 1.0 / RAW_SCALE, _random_slice(_gaussian_bank(inv.size), inv.shape, rng),
                          model.disparity_sigma, -RAW_OFFSET / RAW_SCALE, dtype=cv2.CV_16U)
    np.minimum(raw, RAW_INVALID, out=raw)
    if model.projector_shadow:
        if shadow is None:
            proj_u = projector_columns(inv, fx)
            shadow = shadowed(proj_u, min_from_right(proj_u))
        np.putmask(raw, shadow, RAW_INVALID)
    depth_mm = np.take(disparity_lut(model.min_range, model.max_range), raw)
    if model.edge_hole_probability > 0:
        if edges is None:
            edges = depth_edges(inv, model.edge_jump)
        holes = edges & _random_slice(_hole_bank(inv.size, model.edge_hole_probability), inv.shape, rng)
        np.putmask(depth_mm, holes, 0)
    return depth_mm
