"""Parameters of the realsense node (config/realsense.yaml)."""
from dataclasses import dataclass

from jaco_hand_teleop.config_loading import param


@dataclass(frozen=True)
class RealSenseConfig:
    """Which RealSense (or which recording), which streams, what to publish."""

    bag: str = param("", doc="recording to play (.bag or .db3, as librealsense writes them); empty: a live camera")
    serial: str = param("", doc="serial number of the camera to open; empty: the first one found")
    width: int = param(640, unit="px", low=1, high=4096)
    height: int = param(480, unit="px", low=1, high=4096)
    fps: int = param(30, unit="Hz", low=1, high=300)
    publish_rgb: bool = param(True)
    align_to_color: bool = param(True, doc="depth reprojected into the colour camera (needs a colour stream)")
    frame_id: str = param("camera_color_optical_frame", doc="frame of the published images when aligned to colour")
    depth_frame_id: str = param("camera_depth_optical_frame", doc="frame of the depth image when not aligned")
    repeat: bool = param(False, doc="play the recording in a loop (else the node ends with it)")
    frame_timeout: float = param(1.0, unit="s", low=0.05, high=60.0, doc="no frame for this long: error")
