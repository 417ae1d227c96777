"""The Kinect v1's 11-bit raw disparity and its relation to depth (OpenKinect's calibration).

depth [m] = 1 / (RAW_SCALE * raw + RAW_OFFSET); raw 2047 (and anything at or beyond the pole of that formula)
means "no reading". One raw step is RAW_SCALE * depth^2 [m], so depth resolution falls with distance squared:
about 1.5 mm at 0.7 m and 28 mm at 3 m.
"""
import functools

import numpy as np

RAW_SCALE = -0.0030711016     # [1/m per raw count]
RAW_OFFSET = 3.3309495161     # [1/m]
RAW_INVALID = 2047            # the Kinect's "no reading" value
_RAW_MAX_VALID = 1079         # the largest raw value whose depth fits in uint16 mm (< 65.535 m; pole at ~1084.6)


def disparity_to_mm(raw: np.ndarray) -> np.ndarray:
    """Depth [mm] (uint16, 0 = no reading) for raw 11-bit disparities (any integer array)."""
    raw = np.asarray(raw)
    valid = raw <= _RAW_MAX_VALID
    inv = RAW_SCALE * np.where(valid, raw, 0).astype(np.float32) + np.float32(RAW_OFFSET)
    mm = np.rint(np.float32(1000.0) / inv)
    return np.where(valid, mm, 0).astype(np.uint16)


def mm_to_disparity(depth_mm: np.ndarray) -> np.ndarray:
    """Raw 11-bit disparities (uint16) of depths [mm]; 0 mm (no reading) and depths the sensor cannot represent
    (raw outside 0..1079) give RAW_INVALID. Exact inverse of disparity_to_mm from 0.57 m on, where one count is
    more than 1 mm; nearer, within 1 mm."""
    mm = np.asarray(depth_mm, np.float32)
    with np.errstate(divide="ignore"):
        raw = np.rint((np.float32(1000.0) / mm - np.float32(RAW_OFFSET)) / np.float32(RAW_SCALE))
    ok = (mm > 0) & (raw >= 0) & (raw <= _RAW_MAX_VALID)
    return np.where(ok, raw, RAW_INVALID).astype(np.uint16)


@functools.lru_cache(maxsize=8)
def disparity_lut(min_range: float, max_range: float) -> np.ndarray:
    """Depth [mm] (uint16) of every raw disparity 0..2047, 0 = no reading, also outside [min_range, max_range]
    [m]: index it with a raw image (``lut[raw]``) to convert a whole frame. Read-only."""
    mm = disparity_to_mm(np.arange(RAW_INVALID + 1))
    mm[(mm < min_range * 1000.0) | (mm > max_range * 1000.0)] = 0
    mm.flags.writeable = False
    return mm
