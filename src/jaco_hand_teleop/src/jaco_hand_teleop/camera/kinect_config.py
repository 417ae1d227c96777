"""Parameters of the kinect node (config/kinect.yaml)."""
from dataclasses import dataclass
from typing import Tuple

from jaco_hand_teleop.config_loading import param


@dataclass(frozen=True)
class KinectConfig:
    """Which Kinect, which library, what to publish."""

    library: str = param("", doc="libfreenect.so.0.5 path; empty: Debian's, or fakenect's if FAKENECT_PATH is set")
    device_index: int = param(0, low=0, high=15)
    frame_id: str = param("camera_depth_optical_frame")
    rgb_frame_id: str = param("camera_rgb_optical_frame")
    rgb_in_depth: Tuple[float, ...] = param((0.025, 0.0, 0.0), unit="m", length=3, low=-0.2, high=0.2,
                                            doc="RGB camera origin in the depth optical frame (axes parallel), "
                                                "published as a static tf")
    publish_rgb: bool = param(True)
    min_range: float = param(0.4, unit="m", low=0.3, high=10.0)
    max_range: float = param(4.0, unit="m", low=0.3, high=10.0)
    frame_timeout: float = param(1.0, unit="s", low=0.05, high=60.0)

    def __post_init__(self):
        if self.min_range >= self.max_range:
            raise ValueError(f"min_range ({self.min_range} m) must be below max_range ({self.max_range} m)")
