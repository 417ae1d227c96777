"""An Intel RealSense (D4xx, SR30x, L515) or one of its recordings through pyrealsense2: depth in millimetres,
aligned to the colour camera, with the intrinsics the device reports. No rospy."""
import os
from dataclasses import dataclass
from typing import Optional

import numpy as np

from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics
from jaco_hand_teleop.camera.realsense_config import RealSenseConfig
from jaco_hand_teleop.errors import ConfigError, HardwareError


def depth_units_to_mm(raw: np.ndarray, depth_scale: float) -> np.ndarray:
    """uint16 depth [mm] (0 = no reading) of ``raw`` device units of ``depth_scale`` [m] each (D4xx: 0.001,
    SR305: 0.000125); beyond 65.535 m saturates."""
    if abs(depth_scale - 0.001) < 1e-9:
        return np.asarray(raw, np.uint16)
    mm = np.rint(np.asarray(raw, np.float32) * np.float32(depth_scale * 1000.0))
    return np.minimum(mm, 65535).astype(np.uint16)


def intrinsics_of(profile) -> CameraIntrinsics:
    """The pinhole part of a pyrealsense2 video stream profile's intrinsics [px] (D4xx colour distortion is
    about zero; depth aligned to colour takes the colour camera's)."""
    i = profile.as_video_stream_profile().get_intrinsics()
    return CameraIntrinsics(width=i.width, height=i.height, fx=i.fx, fy=i.fy, cx=i.ppx, cy=i.ppy)


@dataclass(frozen=True)
class RealSenseFrame:
    """One frame set: depth [mm] and, if streamed, rgb, both in the frame of ``intrinsics``."""

    depth_mm: np.ndarray                 # uint16 HxW [mm], 0 = no reading
    rgb: Optional[np.ndarray]            # uint8 HxWx3 or None
    intrinsics: CameraIntrinsics         # of the depth image (the colour camera's when aligned)
    rgb_intrinsics: Optional[CameraIntrinsics]
    device_time: float                   # [s] the device's timestamp


class RealSense:
    """A started pipeline on the first (or ``cfg.serial``) camera, or playing ``cfg.bag`` (every frame, as fast as
    :meth:`read` is called)."""

    def __init__(self, cfg: RealSenseConfig, rs=None):
        if rs is None:
            import pyrealsense2 as rs
        self.rs, self.cfg = rs, cfg
        config = rs.config()
        if cfg.bag:
            if not os.path.isfile(cfg.bag):
                raise ConfigError(f"realsense.bag: no such recording {cfg.bag!r}")
            config.enable_device_from_file(cfg.bag, repeat_playback=cfg.repeat)
        else:
            serials = [d.get_info(rs.camera_info.serial_number) for d in rs.context().query_devices()]
            if not serials:
                raise HardwareError("realsense: no RealSense camera found (USB 3 port? udev rules? or play a "
                                    "recording with bag:=FILE)")
            if cfg.serial and cfg.serial not in serials:
                raise HardwareError(f"realsense: no camera with serial {cfg.serial!r}; found {', '.join(serials)}")
            if cfg.serial:
                config.enable_device(cfg.serial)
            config.enable_stream(rs.stream.depth, cfg.width, cfg.height, rs.format.z16, cfg.fps)
            if cfg.publish_rgb or cfg.align_to_color:
                config.enable_stream(rs.stream.color, cfg.width, cfg.height, rs.format.rgb8, cfg.fps)
        self.pipeline = rs.pipeline()
        try:
            profile = self.pipeline.start(config)
        except RuntimeError as exc:
            raise HardwareError(f"realsense: cannot start {'playback of ' + cfg.bag if cfg.bag else 'the camera'}: "
                                f"{exc}") from None
        device = profile.get_device()
        if cfg.bag:   # frames as fast as they are taken, none dropped: the node paces them by their timestamps
            device.as_playback().set_real_time(False)
        self.depth_scale = device.first_depth_sensor().get_depth_scale()
        streams = {s.stream_type(): s for s in profile.get_streams()}
        self.has_color = rs.stream.color in streams
        if cfg.align_to_color and not self.has_color:
            self.stop()
            raise HardwareError("realsense: align_to_color needs a colour stream, and there is none "
                                "(set align_to_color: false)")
        self.align = rs.align(rs.stream.color) if cfg.align_to_color else None
        self.name = device.get_info(rs.camera_info.name) if device.supports(rs.camera_info.name) else "RealSense"

    def read(self, timeout: float) -> Optional[RealSenseFrame]:
        """The next frame set, waiting up to ``timeout`` [s]; None when none came (or the recording ended)."""
        ok, frames = self.pipeline.try_wait_for_frames(int(timeout * 1000))
        if not ok:
            return None
        if self.align is not None:
            frames = self.align.process(frames)
        depth = frames.get_depth_frame()
        if not depth:
            return None
        color = frames.get_color_frame() if self.has_color and self.cfg.publish_rgb else None
        return RealSenseFrame(
            depth_mm=depth_units_to_mm(np.asanyarray(depth.get_data()), self.depth_scale),
            rgb=self._rgb(color) if color else None,
            intrinsics=intrinsics_of(depth.get_profile()),
            rgb_intrinsics=intrinsics_of(color.get_profile()) if color else None,
            device_time=depth.get_timestamp() * 1e-3)

    def _rgb(self, color) -> Optional[np.ndarray]:
        """uint8 HxWx3 RGB of a colour frame: rgb8 as it is, bgr8 reversed; other formats (a recording's YUYV,
        RAW16) None."""
        fmt, pixels = color.get_profile().format(), np.asanyarray(color.get_data())
        if fmt == self.rs.format.rgb8:
            return pixels.copy()
        if fmt == self.rs.format.bgr8:
            return np.ascontiguousarray(pixels[..., ::-1])
        return None

    def stop(self) -> None:
        try:
            self.pipeline.stop()
        except RuntimeError:
            pass
