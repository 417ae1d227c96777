"""Where the camera is mounted: the body frame ``camera_link`` (REP 103: x forward along the view, y left, z up)
as a pose in the robot base frame, and the optical frames below it (x right, y down, z forward) the way ROS
camera drivers publish them (same origin, rotation rpy = (-pi/2, 0, -pi/2)).

Default mount (config/camera_mount.yaml): on a stand 0.4 m to the robot's left and 0.5 m above its base, looking
forward (+x_base) at the user, who stands in front of the robot facing it. In that pose the optical z is +x_base,
optical x is -y_base and optical y is -z_base: hand up moves the tool up, the user's right is the robot's left."""
from dataclasses import dataclass
from typing import Tuple

import numpy as np
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.config_loading import param

OPTICAL_RPY = (-np.pi / 2, 0.0, -np.pi / 2)  # [rad] camera_link -> *_optical_frame, as every ROS camera driver


def pose_from_xyz_rpy(xyz, rpy) -> np.ndarray:
    """4x4 pose from a translation ``xyz`` [m] and fixed-axis roll, pitch, yaw ``rpy`` [rad]
    (R = Rz(yaw)·Ry(pitch)·Rx(roll), as in URDF and tf)."""
    pose = np.eye(4)
    pose[:3, :3] = Rotation.from_euler("xyz", np.asarray(rpy, float)).as_matrix()
    pose[:3, 3] = np.asarray(xyz, float)
    return pose


def xyz_rpy_from_pose(pose: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """Inverse of :func:`pose_from_xyz_rpy`: (xyz [m], rpy [rad])."""
    return np.asarray(pose, float)[:3, 3].copy(), Rotation.from_matrix(np.asarray(pose, float)[:3, :3]).as_euler("xyz")


OPTICAL_IN_BODY = pose_from_xyz_rpy((0.0, 0.0, 0.0), OPTICAL_RPY)  # optical frame in camera_link


@dataclass(frozen=True)
class CameraMountConfig:
    """The mount as published by the camera_mount node; see config/camera_mount.yaml."""

    parent_frame: str = param("j2n6s300_link_base", doc="robot base frame the mount is given in")
    frame: str = param("camera_link", doc="camera body frame (REP 103: x forward, y left, z up)")
    xyz: Tuple[float, ...] = param((0.0, 0.4, 0.5), unit="m", length=3, low=-10.0, high=10.0)
    rpy: Tuple[float, ...] = param((0.0, 0.0, 0.0), unit="rad", length=3, low=-6.3, high=6.3)
    optical_frames: Tuple[str, ...] = param(("camera_depth_optical_frame",),
                                            doc="optical frames published below frame (x right, y down, z forward); "
                                                "empty: the camera's driver publishes them")

    def body_pose(self) -> np.ndarray:
        """camera_link in the parent frame (4x4)."""
        return pose_from_xyz_rpy(self.xyz, self.rpy)


def mount_yaml(cfg: CameraMountConfig, note: str) -> str:
    """config/camera_mount.yaml for ``cfg``, with ``note`` (e.g. how it was calibrated) as a comment."""
    def floats(values):
        return "[" + ", ".join(f"{v:.4f}" for v in values) + "]"
    return (f"# Where the camera is: its body frame camera_link (REP 103: x forward along the view, y left, z up) in the\n"
            f"# robot's base frame, published as a static tf by the camera_mount node (launch/camera_mount.launch;\n"
            f"# declared in jaco_hand_teleop/camera/camera_mount.py).\n"
            f"# {note}\n"
            f"camera_mount:\n"
            f"  parent_frame: {cfg.parent_frame}  # robot base frame\n"
            f"  frame: {cfg.frame}  # camera body frame\n"
            f"  xyz: {floats(cfg.xyz)}  # [m] camera_link origin in the base frame\n"
            f"  rpy: {floats(cfg.rpy)}  # [rad] fixed-axis roll, pitch, yaw\n"
            f"  optical_frames: [{', '.join(cfg.optical_frames)}]  # published below camera_link (drivers' rotation)\n")
