"""Validation of an incoming depth image and its coarse copy for the candidate search."""
from dataclasses import dataclass

import cv2
import numpy as np

from jaco_hand_teleop.errors import TeleopError

_ACCEPTED = "a 2-D uint16 array [mm] or float32/float64 array [m]"


class InvalidDepthImage(TeleopError, ValueError):
    """The depth image cannot be used (wrong type, shape or size); the message says what is expected."""


@dataclass(frozen=True)
class DepthImage:
    """A validated depth image: full resolution in millimetres and a coarse sub-sampled copy in metres.

    Both use 0 for "no reading" (holes, NaN, readings outside the sensor's range)."""

    depth_mm: np.ndarray   # uint16 HxW [mm]
    coarse: np.ndarray     # float32 (H/step)x(W/step) [m], pixel (i, j) samples depth_mm[i*step, j*step]
    step: int              # [px] coarse sub-sampling
    valid_fraction: float  # [0..1] share of coarse pixels with a reading


def fill_sparse_holes(depth_mm: np.ndarray, half_width: int, dense_fraction: float) -> np.ndarray:
    """``depth_mm`` (uint16 [mm], 0 = hole) with its holes filled when it is sparse: when fewer than
    ``dense_fraction`` of the pixels within 1 px of a reading have one (active stereo at range reads in
    speckles; a Kinect's holes are bands, ~97 % dense by this measure): each hole within ``half_width`` [px] of a
    reading takes the depth of its nearest reading (a surface's outline moves by at most half the gap between
    its readings and the next surface's). Dense images are returned unchanged."""
    valid = depth_mm > 0
    count = int(np.count_nonzero(valid))
    if half_width <= 0 or count == 0:
        return depth_mm
    near = int(np.count_nonzero(cv2.dilate(valid.view(np.uint8), np.ones((3, 3), np.uint8))))
    if count >= dense_fraction * near:
        return depth_mm
    distance, labels = cv2.distanceTransformWithLabels((~valid).view(np.uint8), cv2.DIST_L2, 3,
                                                       labelType=cv2.DIST_LABEL_PIXEL)
    reading = np.zeros(int(labels.max()) + 1, np.uint16)
    reading[labels[valid]] = depth_mm[valid]       # each reading is its own label
    return np.where(valid | (distance > half_width), depth_mm, reading[labels])


def prepare_depth(image: np.ndarray, width: int, height: int, step: int, min_range: float,
                  max_range: float, hole_fill_px: int = 0, dense_fraction: float = 0.0) -> DepthImage:
    """Check ``image`` against the camera size ``width`` x ``height`` [px] and build its :class:`DepthImage`;
    a sparse image's holes are filled first (:func:`fill_sparse_holes` with ``hole_fill_px``, ``dense_fraction``).

    Accepts uint16 [mm] (0 = no reading) and float [m] (0 or NaN = no reading). Raises InvalidDepthImage."""
    if not isinstance(image, np.ndarray) or image.ndim != 2:
        shape = getattr(image, "shape", None)
        raise InvalidDepthImage(f"depth image must be {_ACCEPTED}, got {type(image).__name__} of shape {shape}")
    if image.shape != (height, width):
        raise InvalidDepthImage(f"depth image is {image.shape[1]}x{image.shape[0]} but the camera is "
                                f"{width}x{height}")
    if image.dtype == np.uint16:
        depth_mm = image
    elif image.dtype in (np.float32, np.float64):
        metres = np.nan_to_num(image, nan=0.0, posinf=0.0, neginf=0.0)
        depth_mm = np.clip(metres * 1000.0 + 0.5, 0, 65535).astype(np.uint16)
    else:
        raise InvalidDepthImage(f"depth image must be {_ACCEPTED}, got dtype {image.dtype}")
    depth_mm = fill_sparse_holes(depth_mm, hole_fill_px, dense_fraction)
    coarse = depth_mm[::step, ::step].astype(np.float32) * np.float32(0.001)
    coarse[(coarse < min_range) | (coarse > max_range)] = 0.0
    valid_fraction = float(np.count_nonzero(coarse)) / coarse.size
    return DepthImage(depth_mm=depth_mm, coarse=coarse, step=step, valid_fraction=valid_fraction)
