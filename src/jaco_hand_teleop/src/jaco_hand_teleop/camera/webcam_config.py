"""Parameters of the webcam node (config/webcam.yaml)."""
from dataclasses import dataclass

from jaco_hand_teleop.config_loading import param


@dataclass(frozen=True)
class WebcamConfig:
    """Which camera (or video file), what to ask of it, how to describe it."""

    device: str = param("0", doc="V4L2 camera: index (0) or /dev/videoN; anything else is a video file played back")
    width: int = param(640, unit="px", low=0, high=7680, doc="requested capture width; 0 = the camera's default")
    height: int = param(480, unit="px", low=0, high=4320, doc="requested capture height; 0 = the camera's default")
    fps: float = param(0.0, unit="Hz", low=0.0, high=240.0,
                       doc="requested camera rate / video playback rate; 0 = the camera's default, the file's own")
    loop: bool = param(False, doc="a video file starts over at its end (else the node exits 0 there)")
    encoding: str = param("rgb8", choices=("rgb8", "bgr8"))
    frame_id: str = param("camera_rgb_optical_frame")
    calibration_file: str = param("", doc="camera_calibration YAML (K, D); empty: a pinhole of horizontal_fov")
    horizontal_fov: float = param(1.0472, unit="rad", low=0.1, high=3.0,
                                  doc="field of view across the image when there is no calibration file (60 deg)")
    frame_timeout: float = param(2.0, unit="s", low=0.1, high=60.0, doc="a camera silent this long stops the node")
