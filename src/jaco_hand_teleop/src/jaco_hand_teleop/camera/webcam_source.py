"""Frames from a V4L2 camera or a video file through OpenCV (cv2.VideoCapture), as BGR arrays."""
import os
import re
from typing import Optional

import cv2
import numpy as np

from jaco_hand_teleop.errors import HardwareError

_CAMERA = re.compile(r"^(?:/dev/video)?(\d+)$")


def is_camera(device: str) -> bool:
    """True for a V4L2 camera ("0", "/dev/video2"), False for a video file path."""
    return _CAMERA.match(device) is not None


class WebcamSource:
    """An opened camera or video file. ``width``/``height``/``fps`` are requests to a camera (0: its default);
    a file plays at its own size and rate."""

    def __init__(self, device: str, width: int = 0, height: int = 0, fps: float = 0.0):
        self.device = device
        self.is_file = not is_camera(device)
        if self.is_file:
            self._capture = cv2.VideoCapture(device)
        else:
            index = int(_CAMERA.match(device).group(1))
            if not os.path.exists(f"/dev/video{index}"):  # said in one line here, before OpenCV warns on its own
                raise HardwareError(f"webcam: no V4L2 camera /dev/video{index} (is it plugged in? `ls /dev/video*`)")
            self._capture = cv2.VideoCapture(index, cv2.CAP_V4L2)
            for prop, value in ((cv2.CAP_PROP_FRAME_WIDTH, width), (cv2.CAP_PROP_FRAME_HEIGHT, height),
                                (cv2.CAP_PROP_FPS, fps)):
                if value:
                    self._capture.set(prop, value)
        if not self._capture.isOpened():
            what = "video file" if self.is_file else "V4L2 camera"
            raise HardwareError(f"webcam: cannot open {what} {device!r}"
                                + ("" if self.is_file else " (no such camera, or in use by another program)"))

    @property
    def frame_rate(self) -> float:
        """[Hz] the rate the source reports (a file's own rate; 0 when unknown)."""
        rate = self._capture.get(cv2.CAP_PROP_FPS)
        return float(rate) if rate and np.isfinite(rate) and rate > 0 else 0.0

    def read(self) -> Optional[np.ndarray]:
        """The next frame (HxWx3 uint8 BGR), None at the end of a file or when the camera delivers nothing."""
        ok, frame = self._capture.read()
        return frame if ok and frame is not None and frame.ndim == 3 else None

    def rewind(self) -> None:
        """Back to the first frame of a file."""
        self._capture.set(cv2.CAP_PROP_POS_FRAMES, 0)

    def close(self) -> None:
        self._capture.release()
