"""A Kinect v1-like depth sensor model: turns exact depth [m] into what the Kinect would report [mm].

Effects, in order: the IR projector's shadow (no reading where the projector, BASELINE to the right of the IR
camera, cannot see the surface: a band left of every foreground edge), no reading nearer than ``min_range`` or
beyond ``max_range``, Gaussian noise on the disparity and its quantisation to whole 11-bit disparity counts
(so the depth step grows with distance squared, see disparity.py), and holes at depth discontinuities.
"""
import functools
from dataclasses import dataclass

import cv2
import numpy as np

from jaco_hand_teleop.camera.disparity import RAW_OFFSET, RAW_SCALE, disparity_to_mm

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
def _noise_bank(size: int) -> np.ndarray:
    """Three frames' worth of unit Gaussian samples (float32), drawn once; frames take random slices of it."""
    return np.random.default_rng(12345).standard_normal(3 * size, dtype=np.float32)


def projector_shadow(inverse_depth: np.ndarray, fx: float) -> np.ndarray:
    """Mask of pixels the projector cannot light, from ``inverse_depth`` [1/m] (0 = nothing): a farther surface
    hidden behind a nearer one as seen from BASELINE to the right (scanning each row from the right, the
    projector column of a lit pixel never exceeds that of any pixel right of it)."""
    width = inverse_depth.shape[1]
    proj_u = np.arange(width, dtype=np.float32) - np.float32(fx * BASELINE) * inverse_depth  # projector column
    rev = np.ascontiguousarray(proj_u[:, ::-1])
    running_min = np.minimum.accumulate(rev, axis=1)[:, ::-1]
    return proj_u > running_min + np.float32(0.5)


def apply_kinect_noise(depth_m: np.ndarray, fx: float, rng: np.random.Generator,
                       model: KinectNoise = KinectNoise()) -> np.ndarray:
    """Depth [mm] (uint16, 0 = no reading) a Kinect would report for exact depth ``depth_m`` [m] (float32,
    inf or NaN = nothing); ``fx`` [px] is the focal length, ``rng`` draws the noise."""
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = np.float32(1.0) / depth_m.astype(np.float32, copy=False)
    inv[~np.isfinite(inv)] = 0.0
    no_reading = (inv > np.float32(1.0 / model.min_range)) | (inv < np.float32(1.0 / model.max_range))
    if model.projector_shadow:
        no_reading |= projector_shadow(inv, fx)
    bank = _noise_bank(inv.size)
    start = int(rng.integers(0, bank.size - inv.size))
    noise = bank[start:start + inv.size].reshape(inv.shape)
    raw = (inv - np.float32(RAW_OFFSET)) * np.float32(1.0 / RAW_SCALE) + np.float32(model.disparity_sigma) * noise
    raw[no_reading] = 2047
    depth_mm = disparity_to_mm(np.clip(np.rint(raw), 0, 2047).astype(np.uint16))
    if model.edge_hole_probability > 0:
        kernel = np.ones((3, 3), np.uint8)
        edges = (cv2.dilate(inv, kernel) - cv2.erode(inv, kernel)) > np.float32(model.edge_jump)
        rows, cols = np.nonzero(edges)
        drop = rng.random(rows.size) < model.edge_hole_probability
        depth_mm[rows[drop], cols[drop]] = 0
    return depth_mm
