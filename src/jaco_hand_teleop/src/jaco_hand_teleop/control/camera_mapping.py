"""The camera -> robot base transform and the motion scale that map palm motion onto tool motion.

The transform is data: the regulator node looks it up in tf (base -> the observation's frame) and hands it over,
so any camera whose driver publishes its frames works. For the default mount (config/camera_mount.yaml) the
camera faces the user, who faces the robot's front (+x of the base): the optical frame (x right, y down,
z forward) then has z = +x_base, x = -y_base and y = -z_base. The user's right is +y_base, which the camera sees
as -x: a hand moving to the user's right moves the tool to the user's right (+y_base); hand up (-y optical) moves
the tool up."""
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class CameraMapping:
    """``rotation`` (3x3, base <- camera), ``translation`` [m] (camera origin in the base frame), ``scale`` [1]."""

    rotation: np.ndarray
    translation: np.ndarray
    scale: float

    @staticmethod
    def from_pose(pose: np.ndarray, scale: float) -> "CameraMapping":
        """From the camera's optical frame pose in the base frame (4x4, e.g. from a tf lookup)."""
        pose = np.asarray(pose, float)
        return CameraMapping(pose[:3, :3].copy(), pose[:3, 3].copy(), float(scale))

    def point(self, p_camera: np.ndarray) -> np.ndarray:
        """A point [m] of the optical frame in the base frame (unscaled)."""
        return self.rotation @ np.asarray(p_camera, float) + self.translation

    def displacement(self, d_camera: np.ndarray) -> np.ndarray:
        """Tool displacement [m, base frame] for a palm displacement ``d_camera`` [m, optical frame]."""
        return self.scale * (self.rotation @ np.asarray(d_camera, float))

    def rotation_change(self, r_camera: np.ndarray) -> np.ndarray:
        """A rotation change (3x3) expressed in the optical frame, expressed in the base frame."""
        return self.rotation @ r_camera @ self.rotation.T
