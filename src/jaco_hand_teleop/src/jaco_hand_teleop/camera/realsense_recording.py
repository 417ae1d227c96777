"""Write a librealsense recording (what ``rs.recorder`` writes: .db3 from librealsense 2.57 on, .bag before) from
frames of our own, through a software device, so the realsense node can be tested without a camera."""
import time
from typing import Iterable, Optional, Tuple

import numpy as np

from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics


def _stream(rs, kind, uid: int, k: CameraIntrinsics, fps: int, bpp: int, fmt):
    intr = rs.intrinsics()
    intr.width, intr.height, intr.fx, intr.fy, intr.ppx, intr.ppy = k.width, k.height, k.fx, k.fy, k.cx, k.cy
    intr.model, intr.coeffs = rs.distortion.none, [0.0] * 5
    s = rs.video_stream()
    s.type, s.index, s.uid, s.width, s.height, s.fps, s.bpp, s.fmt, s.intrinsics = \
        kind, 0, uid, k.width, k.height, fps, bpp, fmt, intr
    return s


def _frame(rs, pixels: np.ndarray, bpp: int, number: int, stamp_ms: float, profile):
    f = rs.software_video_frame()
    f.pixels, f.bpp, f.stride = np.ascontiguousarray(pixels), bpp, pixels.shape[1] * bpp
    f.timestamp, f.domain, f.frame_number = stamp_ms, rs.timestamp_domain.hardware_clock, number
    f.profile = profile.as_video_stream_profile()
    return f


def write_recording(path: str, frames: Iterable[Tuple[np.ndarray, Optional[np.ndarray]]], intrinsics: CameraIntrinsics,
                    depth_scale: float, fps: int, color_format: str = "rgb8", rs=None) -> int:
    """Record ``frames`` (raw depth uint16 HxW in units of ``depth_scale`` [m], rgb uint8 HxWx3 or None) at
    ``fps`` [Hz] into ``path``, depth and colour from one camera (identity extrinsics, ``intrinsics`` [px]).
    Takes the recording's duration: the recorder stamps each frame when it arrives, and playback keeps those
    times. ``color_format``: rgb8 or bgr8 (the colour stream's byte order; ``rgb`` is RGB either way). Returns the
    number of frames written."""
    if rs is None:
        import pyrealsense2 as rs
    device = rs.software_device()
    depth_sensor, color_sensor = device.add_sensor("Depth"), device.add_sensor("Color")
    depth_profile = depth_sensor.add_video_stream(_stream(rs, rs.stream.depth, 0, intrinsics, fps, 2, rs.format.z16))
    color_profile = color_sensor.add_video_stream(_stream(rs, rs.stream.color, 1, intrinsics, fps, 3,
                                                          getattr(rs.format, color_format)))
    channel_order = slice(None, None, -1) if color_format == "bgr8" else slice(None)
    depth_sensor.add_read_only_option(rs.option.depth_units, float(depth_scale))
    same_place = rs.extrinsics()
    same_place.rotation, same_place.translation = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0]
    depth_profile.register_extrinsics_to(color_profile, same_place)
    recorder = rs.recorder(path, device)
    queue = rs.frame_queue(8)
    depth_sensor.open(depth_profile)
    color_sensor.open(color_profile)
    depth_sensor.start(queue)
    color_sensor.start(queue)
    count, start = 0, time.monotonic()
    blank = np.zeros((intrinsics.height, intrinsics.width, 3), np.uint8)
    for count, (depth, rgb) in enumerate(frames, 1):
        stamp = (count - 1) * 1000.0 / fps
        depth_sensor.on_video_frame(_frame(rs, np.asarray(depth, np.uint16), 2, count, stamp, depth_profile))
        color = blank if rgb is None else np.ascontiguousarray(np.asarray(rgb, np.uint8)[..., channel_order])
        color_sensor.on_video_frame(_frame(rs, color, 3, count, stamp, color_profile))
        while queue.poll_for_frame():
            pass
        time.sleep(max(0.0, start + count / fps - time.monotonic()))  # the recorder stamps frames on arrival
    for sensor in (depth_sensor, color_sensor):
        sensor.stop()
        sensor.close()
    del recorder   # closes the file
    return count
