"""Pinhole intrinsics of a depth camera (optical frame: x right, y down, z forward)."""
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class CameraIntrinsics:
    """Image size [px] and pinhole parameters [px] of an undistorted camera."""

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float

    def __post_init__(self):
        if self.width <= 0 or self.height <= 0:
            raise ValueError(f"image size must be positive, got {self.width}x{self.height}")
        if not (self.fx > 0 and self.fy > 0):
            raise ValueError(f"focal lengths must be > 0 px, got fx={self.fx}, fy={self.fy}")

    @property
    def k_matrix(self) -> np.ndarray:
        """The 3x3 camera matrix K [px]."""
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    def project(self, points: np.ndarray) -> np.ndarray:
        """Pixel coordinates (u, v) [px] of points (..., 3) [m] in the optical frame (z > 0)."""
        p = np.asarray(points, float)
        return np.stack([self.fx * p[..., 0] / p[..., 2] + self.cx, self.fy * p[..., 1] / p[..., 2] + self.cy], -1)

    def back_project(self, u, v, z) -> np.ndarray:
        """Points (..., 3) [m] seen at pixel (u, v) [px] with depth z [m]."""
        z = np.asarray(z, float)
        points = np.empty(np.broadcast(u, v, z).shape + (3,))
        points[..., 0] = (np.asarray(u, float) - self.cx) * z / self.fx
        points[..., 1] = (np.asarray(v, float) - self.cy) * z / self.fy
        points[..., 2] = z
        return points


# The Kinect v1 at 640x480, nominal values (ROS openni_camera defaults): the IR (depth) camera and the RGB camera.
KINECT_V1_DEPTH = CameraIntrinsics(width=640, height=480, fx=580.0, fy=580.0, cx=319.5, cy=239.5)
KINECT_V1_RGB = CameraIntrinsics(width=640, height=480, fx=525.0, fy=525.0, cx=319.5, cy=239.5)
