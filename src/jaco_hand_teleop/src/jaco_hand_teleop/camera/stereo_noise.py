"""Active-stereo depth sensor models (Intel RealSense D4xx; a sparse SR305-like one): exact inverse depth [1/m]
in, what the camera would report [mm] out.

Effects: Gaussian depth noise growing with depth squared (``subpixel`` disparity error over focal length times
baseline), smooth over ``noise_size`` pixels (block matching correlates neighbouring pixels' errors), the occlusion band left of every foreground edge (the second imager, ``baseline`` to the right,
cannot see there: the same geometry as the Kinect's projector shadow), holes at depth discontinuities, no reading
outside ``min_range`` .. ``max_range``, and blob-shaped holes (low-texture patches, IR speckle dropping out)
covering all but ``valid_fraction`` of the image. Noise and hole patterns are drawn once per image size (smooth
random fields, the holes' thresholded at that quantile) and shifted at random per frame, like the Kinect model's
sample banks."""
import functools
from dataclasses import dataclass
from typing import Tuple

import cv2
import numpy as np

from jaco_hand_teleop.camera.kinect_noise import depth_edges, min_from_right, projector_columns, shadowed


@dataclass(frozen=True)
class ActiveStereoNoise:
    """Parameters of an active-stereo camera (defaults: a RealSense D435 in a living room)."""

    min_range: float = 0.2              # [m] nearer than this: no reading
    max_range: float = 4.0              # [m] farther than this: no reading
    baseline: float = 0.05              # [m] between the two imagers, along +x
    subpixel: float = 0.08              # [px] std of the disparity error
    noise_size: float = 3.0             # [px] spatial scale (Gaussian sigma) over which that error is correlated
    edge_jump: float = 0.05             # [1/m] an inverse-depth step this large within 3x3 px is an edge
    valid_fraction: float = 0.93        # [0..1] share of the pixels the blob holes leave
    hole_size: float = 2.0              # [px] spatial scale (Gaussian sigma) of the blob holes


# A RealSense SR305 at its range limit as the real frames show it: ~20 % of the pixels carry depth.
SPARSE_SR305 = ActiveStereoNoise(min_range=0.2, max_range=1.5, baseline=0.035, subpixel=0.1,
                                 valid_fraction=0.2, hole_size=1.0)


@functools.lru_cache(maxsize=8)
def _smooth_field(shape: Tuple[int, int], size: float, seed: int) -> np.ndarray:
    """Unit-variance Gaussian noise twice the image ``shape`` in each direction, smooth over ``size`` [px]
    (float32, drawn once with ``seed``); frames take random windows of it."""
    field = np.random.default_rng(seed).standard_normal((2 * shape[0], 2 * shape[1])).astype(np.float32)
    field = cv2.GaussianBlur(field, (0, 0), size)
    return field / np.float32(field.std())


def _window(field: np.ndarray, shape: Tuple[int, int], rng: np.random.Generator) -> np.ndarray:
    r0, c0 = int(rng.integers(0, shape[0])), int(rng.integers(0, shape[1]))
    return field[r0:r0 + shape[0], c0:c0 + shape[1]]


@functools.lru_cache(maxsize=8)
def _hole_field(shape: Tuple[int, int], valid_fraction: float, hole_size: float) -> np.ndarray:
    """A bool field twice the image ``shape`` in each direction, True (a reading) on ``valid_fraction`` of it, in
    blobs of about ``hole_size`` [px] (drawn once with a fixed seed)."""
    field = _smooth_field(shape, hole_size, 2468)
    return field >= np.quantile(field, 1.0 - valid_fraction)


def apply_stereo_noise(inverse_depth: np.ndarray, fx: float, rng: np.random.Generator,
                       model: ActiveStereoNoise = ActiveStereoNoise()) -> np.ndarray:
    """Depth [mm] (uint16, 0 = no reading) an active-stereo camera ``model`` with focal length ``fx`` [px] would
    report for exact ``inverse_depth`` [1/m] (float32, 0 = nothing); ``rng`` draws the noise."""
    inv = inverse_depth.astype(np.float32, copy=False)
    with np.errstate(divide="ignore"):
        z = np.where(inv > 0, np.float32(1.0) / inv, np.float32(0.0))
    sigma = z * z * np.float32(model.subpixel / (fx * model.baseline))   # [m]
    noisy = z + sigma * _window(_smooth_field(inv.shape, model.noise_size, 1357), inv.shape, rng)
    valid = (inv > 0) & (noisy >= model.min_range) & (noisy <= model.max_range)
    proj_u = projector_columns(inv, fx, baseline=model.baseline)
    valid &= ~shadowed(proj_u, min_from_right(proj_u))
    valid &= ~depth_edges(inv, model.edge_jump)
    if model.valid_fraction < 1.0:
        valid &= _window(_hole_field(inv.shape, model.valid_fraction, model.hole_size), inv.shape, rng)
    return np.where(valid, np.rint(noisy * 1000.0), 0).astype(np.uint16)

