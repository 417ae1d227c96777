"""A webcam's intrinsics: read from a ROS camera_calibration YAML file (what `cameracalibrator.py` and
camera_info_manager write), or a pinhole of a stated horizontal field of view when there is no calibration."""
import math
from dataclasses import dataclass
from typing import Tuple

import yaml

from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics
from jaco_hand_teleop.errors import ConfigError

DISTORTION_MODELS = ("plumb_bob", "rational_polynomial")


@dataclass(frozen=True)
class CameraCalibration:
    """Pinhole intrinsics [px] and the lens distortion of the raw image."""

    intrinsics: CameraIntrinsics
    distortion_model: str = "plumb_bob"
    distortion: Tuple[float, ...] = (0.0, 0.0, 0.0, 0.0, 0.0)

    def scaled_to(self, width: int, height: int) -> "CameraCalibration":
        """The same calibration for the camera streaming at ``width`` x ``height`` [px] (same aspect ratio: the
        focal lengths and principal point scale; distortion coefficients act on normalised coordinates and stay).
        Raises ValueError when the aspect ratio differs (a cropped mode needs its own calibration)."""
        k = self.intrinsics
        if (width, height) == (k.width, k.height):
            return self
        sx, sy = width / k.width, height / k.height
        if abs(sx / sy - 1.0) > 0.01:
            raise ValueError(f"the camera streams {width}x{height} but was calibrated at {k.width}x{k.height} "
                             "(another aspect ratio): calibrate this mode")
        scaled = CameraIntrinsics(width=width, height=height, fx=k.fx * sx, fy=k.fy * sy,
                                  cx=(k.cx + 0.5) * sx - 0.5, cy=(k.cy + 0.5) * sy - 0.5)
        return CameraCalibration(scaled, self.distortion_model, self.distortion)


def calibration_from_fov(width: int, height: int, horizontal_fov: float) -> CameraCalibration:
    """An undistorted pinhole with square pixels and ``horizontal_fov`` [rad] across ``width`` [px]."""
    f = 0.5 * width / math.tan(0.5 * horizontal_fov)
    return CameraCalibration(CameraIntrinsics(width=width, height=height, fx=f, fy=f, cx=(width - 1) / 2.0,
                                              cy=(height - 1) / 2.0))


def _matrix(data: dict, key: str, rows: int, cols: int) -> list:
    entry = data.get(key)
    values = entry.get("data") if isinstance(entry, dict) else None
    if not isinstance(values, list) or (cols and len(values) != rows * cols) or \
            not all(isinstance(v, (int, float)) and math.isfinite(v) for v in values):
        raise ConfigError(f"{key}: expected {{rows: {rows}, cols: {cols or 'N'}, data: [numbers]}}")
    return [float(v) for v in values]


def load_calibration(path: str) -> CameraCalibration:
    """The calibration in the camera_calibration YAML file at ``path``; ConfigError (one line naming the file
    and the key) when it cannot be used."""
    try:
        with open(path, encoding="utf-8") as stream:
            data = yaml.safe_load(stream)
    except OSError as exc:
        raise ConfigError(f"camera calibration {path}: {exc.strerror}") from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"camera calibration {path} is not valid YAML: {' '.join(str(exc).split())}") from None
    try:
        if not isinstance(data, dict):
            raise ConfigError("expected a mapping with image_width, image_height, camera_matrix, ...")
        width, height = data.get("image_width"), data.get("image_height")
        if not (isinstance(width, int) and isinstance(height, int) and width > 0 and height > 0):
            raise ConfigError(f"image_width, image_height: expected positive integers, got {width!r}, {height!r}")
        k = _matrix(data, "camera_matrix", 3, 3)
        model = data.get("distortion_model", "plumb_bob")
        if model not in DISTORTION_MODELS:
            raise ConfigError(f"distortion_model: {model!r} is not supported, use one of "
                              + ", ".join(DISTORTION_MODELS))
        distortion = _matrix(data, "distortion_coefficients", 1, 0) if "distortion_coefficients" in data else []
        try:
            intrinsics = CameraIntrinsics(width=width, height=height, fx=k[0], fy=k[4], cx=k[2], cy=k[5])
        except ValueError as exc:
            raise ConfigError(f"camera_matrix: {exc}") from None
    except ConfigError as exc:
        raise ConfigError(f"camera calibration {path}: {exc}") from None
    return CameraCalibration(intrinsics, model, tuple(distortion) or (0.0,) * 5)
