"""Camera-mount calibration, the pure part: where the arm takes the tool to, and the least-squares rigid transform
(Kabsch) that maps what the camera saw there (the palm held at the tool, or the gripper itself) onto where the
tool was by forward kinematics. The camera pose then follows as the optical frame in the base frame."""
from dataclasses import dataclass
from typing import Sequence

import numpy as np

MIN_POINTS = 4
MIN_SPREAD = 0.05   # [m] the points must span at least this much in every direction of a plane (not on a line)


@dataclass(frozen=True)
class MountFit:
    """``pose``: the camera's optical frame in the base frame (4x4); ``residuals`` [m] per point pair."""

    pose: np.ndarray
    residuals: np.ndarray

    @property
    def rms(self) -> float:
        """[m] root-mean-square residual."""
        return float(np.sqrt(np.mean(self.residuals ** 2)))


def fit_camera_pose(points_camera: Sequence[Sequence[float]], points_base: Sequence[Sequence[float]]) -> MountFit:
    """The rigid transform T (rotation, translation; no scale) minimising sum |T p_camera - p_base|^2 over the
    pairs (Kabsch, with the reflection case excluded). Needs >= 4 pairs that do not lie on a line; raises
    ValueError otherwise. Points [m]: in the camera's optical frame and in the robot base frame."""
    cam, base = np.asarray(points_camera, float), np.asarray(points_base, float)
    if cam.ndim != 2 or cam.shape[1] != 3 or cam.shape != base.shape:
        raise ValueError(f"expected two N x 3 point sets of the same size, got {cam.shape} and {base.shape}")
    if len(cam) < MIN_POINTS:
        raise ValueError(f"need at least {MIN_POINTS} point pairs, got {len(cam)}")
    if not (np.all(np.isfinite(cam)) and np.all(np.isfinite(base))):
        raise ValueError("point pairs must be finite")
    cam_mean, base_mean = cam.mean(axis=0), base.mean(axis=0)
    spread = np.linalg.svd(base - base_mean, compute_uv=False) / np.sqrt(len(base))   # [m] RMS extent per axis
    if spread[1] < MIN_SPREAD:
        raise ValueError(f"the tool positions lie too close to a line (spread {spread[0]:.3f}, {spread[1]:.3f} m; "
                         f"need {MIN_SPREAD} m across)")
    u, _, vt = np.linalg.svd((cam - cam_mean).T @ (base - base_mean))
    d = np.sign(np.linalg.det(vt.T @ u.T))
    rotation = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
    pose = np.eye(4)
    pose[:3, :3] = rotation
    pose[:3, 3] = base_mean - rotation @ cam_mean
    residuals = np.linalg.norm(cam @ rotation.T + pose[:3, 3] - base, axis=1)
    return MountFit(pose, residuals)


def calibration_configurations(q_start: Sequence[float], lower: Sequence[float], upper: Sequence[float],
                               step: float, margin: float) -> np.ndarray:
    """Joint positions [rad] to visit: the start, then the first three joints moved by -/+ ``step`` [rad] one at
    a time (6 more), which for a serial arm spreads the tool over a volume around where it was. Each stays
    ``margin`` [rad] inside the limits. Shape (7, dof)."""
    q0 = np.asarray(q_start, float)
    low, high = np.asarray(lower, float) + margin, np.asarray(upper, float) - margin
    configurations = [q0.copy()]
    for joint in range(3):
        for sign in (-1.0, 1.0):
            q = q0.copy()
            q[joint] = np.clip(q0[joint] + sign * step, low[joint], high[joint])
            configurations.append(q)
    return np.array(configurations)


def steady_position(samples: Sequence[Sequence[float]], still_radius: float):
    """The median of ``samples`` (N x 3 [m]) when every one lies within ``still_radius`` [m] of it, else None."""
    points = np.asarray(samples, float).reshape(-1, 3)
    if len(points) == 0:
        return None
    median = np.median(points, axis=0)
    return median if np.all(np.linalg.norm(points - median, axis=1) <= still_radius) else None
