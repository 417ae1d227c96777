"""Parameters of the camera-mount calibration tool (config/calibrate_camera_mount.yaml)."""
from dataclasses import dataclass
from typing import Tuple

from jaco_hand_teleop.config_loading import param


@dataclass(frozen=True)
class CameraMountCalibrationConfig:
    """How the arm moves, how long the palm must be held, when the fit is good enough, where it is written."""

    urdf: str = param("robot_description", doc="robot_description, a jaco_description variant or a URDF path")
    base_link: str = param("j2n6s300_link_base")
    tip_link: str = param("j2n6s300_end_effector")
    step: float = param(0.3, unit="rad", low=0.05, high=1.0, doc="move of each of the first three joints")
    limit_margin: float = param(0.1, unit="rad", low=0.0, high=0.5)
    move_time: float = param(4.0, unit="s", low=0.5, high=30.0, doc="duration of each move")
    settle_time: float = param(1.0, unit="s", low=0.0, high=10.0)
    hold_time: float = param(1.5, unit="s", low=0.2, high=10.0, doc="palm seen steadily this long = one point")
    still_radius: float = param(0.01, unit="m", low=0.001, high=0.1)
    min_confidence: float = param(0.5, unit="1", low=0.0, high=1.0)
    pose_timeout: float = param(30.0, unit="s", low=1.0, high=600.0, doc="no steady palm by then: pose skipped")
    tool_offset: Tuple[float, ...] = param((0.0, 0.0, 0.0), unit="m", length=3, low=-0.5, high=0.5,
                                           doc="the point the camera sees, in the tool frame")
    max_rms: float = param(0.03, unit="m", low=0.001, high=1.0, doc="a worse fit is reported, not written")
    output: str = param("", doc="camera_mount YAML to write; empty: the repository's config/camera_mount.yaml")
