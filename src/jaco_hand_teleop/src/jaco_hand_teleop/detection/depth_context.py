"""What surrounds a point of a depth image: the depth sampled on rings of fixed radii in metres around it,
relative to the point's own depth (the learned palm chooser's and openness model's view of the shape)."""
from typing import Tuple

import numpy as np

RING_RADII = (0.03, 0.05, 0.075, 0.10, 0.13, 0.17, 0.22)  # [m] in the plane at the point's depth
RING_DIRECTIONS = 12   # samples per ring, evenly spaced, the first one towards the arm (straight down the image
                       # for an arm below the hand)
HOLE = 0.5             # [m] value of a sample without a reading: far behind
OFF_IMAGE = -1.0       # value of a sample outside the image: unknown
NEAREST = -0.3         # [m] nearer samples are clipped to this


def _ring_offsets() -> np.ndarray:
    angles = np.arange(RING_DIRECTIONS) * 2.0 * np.pi / RING_DIRECTIONS
    radii = np.asarray(RING_RADII)[:, None]
    return np.stack([(radii * np.cos(angles)).ravel(), (radii * np.sin(angles)).ravel()], axis=1)


RING_OFFSETS = _ring_offsets()  # (K, 2) [m] (down, right) sample offsets, ring by ring from the innermost


def context_names(prefix: str) -> Tuple[str, ...]:
    """Feature names of the samples: ``prefix`` + ring radius [mm] + direction [deg]."""
    return tuple(f"{prefix}_{1000 * r:.0f}mm_{360 * k // RING_DIRECTIONS}deg"
                 for r in RING_RADII for k in range(RING_DIRECTIONS))


def ring_samples(rows: np.ndarray, cols: np.ndarray, depth: np.ndarray, focal: float,
                 shape: Tuple[int, int], arm_direction: Tuple[float, float] = (1.0, 0.0)
                 ) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(rows, cols, inside), each N x K: the pixels [px] of the ring samples around the N points (``rows``,
    ``cols``) [px] at ``depth`` [m] (N,) in an image of ``shape`` with focal length ``focal`` [px], the rings
    turned so that their first direction is ``arm_direction`` (unit (row, col), palm -> arm: the samples are the
    same whichever way the arm enters the image); inside is False for samples beyond the image border (their
    rows/cols are clipped into it)."""
    down, right = np.asarray(arm_direction, float), np.array([-arm_direction[1], arm_direction[0]], float)
    offsets = RING_OFFSETS[:, :1] * down + RING_OFFSETS[:, 1:] * right
    scale = focal / np.asarray(depth, dtype=np.float64)  # [px per m]
    sample_rows = np.round(np.asarray(rows)[:, None] + offsets[None, :, 0] * scale[:, None]).astype(np.intp)
    sample_cols = np.round(np.asarray(cols)[:, None] + offsets[None, :, 1] * scale[:, None]).astype(np.intp)
    inside = (sample_rows >= 0) & (sample_rows < shape[0]) & (sample_cols >= 0) & (sample_cols < shape[1])
    return np.clip(sample_rows, 0, shape[0] - 1), np.clip(sample_cols, 0, shape[1] - 1), inside


def relative_depth(image: np.ndarray, samples: Tuple[np.ndarray, np.ndarray, np.ndarray],
                   depth: np.ndarray) -> np.ndarray:
    """N x K [m]: depth of ``image`` [m, 0 = no reading] at the ``samples`` of :func:`ring_samples` minus the
    points' ``depth`` (N,), clipped to NEAREST..HOLE; HOLE where there is no reading, OFF_IMAGE outside."""
    rows, cols, inside = samples
    values = image[rows, cols].astype(np.float64)
    relative = np.clip(values - np.asarray(depth, dtype=np.float64)[:, None], NEAREST, HOLE)
    return np.where(inside, np.where(values > 0, relative, HOLE), OFF_IMAGE)
