"""Parameters of the synthetic_camera node (config/synthetic_camera.yaml)."""
from dataclasses import dataclass

from jaco_hand_teleop.config_loading import param


@dataclass(frozen=True)
class SyntheticCameraConfig:
    """How the synthetic Kinect renders and publishes. The routine itself is the ``routine`` sub-section, with
    the parameters of control.scripted_hand_routine.ScriptedHandConfig."""

    rate_hz: float = param(30.0, unit="Hz", low=1.0, high=60.0)
    frame_id: str = param("camera_depth_optical_frame")
    mode: str = param("routine", choices=("routine", "random"))
    random_hold_time: float = param(1.0, unit="s", low=0.0, high=600.0, low_open=True)
    noise: bool = param(True)
    publish_rgb: bool = param(True)
    seed: int = param(0, low=0, high=2 ** 31 - 1)
    detect_in_process: bool = param(False)   # also detect the hand and publish /hand (the hand_detector sub-section)
