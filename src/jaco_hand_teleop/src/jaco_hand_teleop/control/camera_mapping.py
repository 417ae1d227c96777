"""The fixed camera -> robot base transform and the motion scale that map palm motion onto tool motion.

Default pose (config/regulator.yaml): the camera stands at the robot and faces the user, who faces the robot's
front (+x of the base). The optical frame (x right, y down, z forward) then has z = +x_base, x = -y_base and
y = -z_base, i.e. rpy = (-pi/2, 0, -pi/2). The user's right is +y_base, which the camera sees as -x: a hand moving
to the user's right moves the tool to the user's right (+y_base); hand up (-y optical) moves the tool up."""
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation


@dataclass(frozen=True)
class CameraMapping:
    """``rotation`` (3x3, base <- camera), ``translation`` [m] (camera origin in the base frame), ``scale`` [1]."""

    rotation: np.ndarray
    translation: np.ndarray
    scale: float

    @staticmethod
    def from_xyz_rpy(xyz, rpy, scale: float) -> "CameraMapping":
        """From the camera origin ``xyz`` [m] and fixed-axis roll, pitch, yaw ``rpy`` [rad] in the base frame
        (R = Rz(yaw)·Ry(pitch)·Rx(roll), as in URDF and tf)."""
        rotation = Rotation.from_euler("xyz", np.asarray(rpy, float)).as_matrix()
        return CameraMapping(rotation, np.asarray(xyz, float), float(scale))

    def point(self, p_camera: np.ndarray) -> np.ndarray:
        """A point [m] of the optical frame in the base frame (unscaled)."""
        return self.rotation @ np.asarray(p_camera, float) + self.translation

    def displacement(self, d_camera: np.ndarray) -> np.ndarray:
        """Tool displacement [m, base frame] for a palm displacement ``d_camera`` [m, optical frame]."""
        return self.scale * (self.rotation @ np.asarray(d_camera, float))

    def rotation_change(self, r_camera: np.ndarray) -> np.ndarray:
        """A rotation change (3x3) expressed in the optical frame, expressed in the base frame."""
        return self.rotation @ r_camera @ self.rotation.T

    def quaternion(self) -> np.ndarray:
        """The rotation as a quaternion (x, y, z, w), for the static tf."""
        return Rotation.from_matrix(self.rotation).as_quat()
