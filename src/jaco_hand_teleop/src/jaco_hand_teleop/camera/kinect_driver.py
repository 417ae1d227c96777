"""Kinect v1 through libfreenect's async C API (ctypes on Debian's libfreenect.so.0.5, or fakenect's).

Depth is requested as FREENECT_DEPTH_11BIT (the only depth format fakenect plays back) and converted to mm
here (disparity.py); RGB as FREENECT_VIDEO_RGB at 640x480. Frames arrive in callbacks during
:meth:`KinectV1.process_events`; :meth:`take_depth` / :meth:`take_rgb` return the newest frame once.
Mirrors a RobotHW-style read contract: open -> process_events/take_* in a loop -> close.
"""
import ctypes
from typing import Optional, Tuple

import numpy as np

from jaco_hand_teleop.errors import HardwareError

# Debian libfreenect0.5; a full path, since fakenect has the same soname and dlopen would match either
FREENECT_LIBRARY = "/usr/lib/x86_64-linux-gnu/libfreenect.so.0.5"
FAKENECT_LIBRARY = "/usr/lib/x86_64-linux-gnu/fakenect/libfreenect.so.0.5"
_RESOLUTION_MEDIUM = 1    # freenect_resolution: 640x480
_DEPTH_11BIT = 0          # freenect_depth_format
_VIDEO_RGB = 0            # freenect_video_format
_DEVICE_CAMERA = 0x04     # freenect_device_flags: the camera only (not the motor or the microphones)
NO_KINECT_HINT = ("plug in a Kinect v1 (USB 045e:02ae) with its power supply and check `lsusb` and the udev "
                  "permissions (Debian's libfreenect0.5 installs /lib/udev/rules.d/60-libfreenect0.5.rules), or set "
                  "FAKENECT_PATH to a fakenect dump directory to play one back")


class FrameMode(ctypes.Structure):
    """freenect_frame_mode (24 bytes, passed by value)."""

    _fields_ = [("reserved", ctypes.c_uint32), ("resolution", ctypes.c_int), ("format", ctypes.c_int32),
                ("bytes", ctypes.c_int32), ("width", ctypes.c_int16), ("height", ctypes.c_int16),
                ("data_bits_per_pixel", ctypes.c_int8), ("padding_bits_per_pixel", ctypes.c_int8),
                ("framerate", ctypes.c_int8), ("is_valid", ctypes.c_int8)]


class _Timeval(ctypes.Structure):
    _fields_ = [("tv_sec", ctypes.c_long), ("tv_usec", ctypes.c_long)]


_FrameCallback = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint32)


def _load(path: str) -> ctypes.CDLL:
    try:
        lib = ctypes.CDLL(path)
    except OSError as exc:
        raise HardwareError(f"cannot load libfreenect from {path!r} ({exc}); install Debian's libfreenect0.5 or "
                            f"set the kinect node's 'library' parameter") from None
    vp, i = ctypes.c_void_p, ctypes.c_int
    lib.freenect_init.argtypes = [ctypes.POINTER(vp), vp]
    lib.freenect_shutdown.argtypes = [vp]
    lib.freenect_select_subdevices.argtypes = [vp, i]
    lib.freenect_select_subdevices.restype = None
    lib.freenect_num_devices.argtypes = [vp]
    lib.freenect_open_device.argtypes = [vp, ctypes.POINTER(vp), i]
    lib.freenect_close_device.argtypes = [vp]
    lib.freenect_find_depth_mode.argtypes = [i, i]
    lib.freenect_find_depth_mode.restype = FrameMode
    lib.freenect_find_video_mode.argtypes = [i, i]
    lib.freenect_find_video_mode.restype = FrameMode
    lib.freenect_set_depth_mode.argtypes = [vp, FrameMode]
    lib.freenect_set_video_mode.argtypes = [vp, FrameMode]
    lib.freenect_set_depth_callback.argtypes = [vp, _FrameCallback]
    lib.freenect_set_depth_callback.restype = None
    lib.freenect_set_video_callback.argtypes = [vp, _FrameCallback]
    lib.freenect_set_video_callback.restype = None
    for name in ("freenect_start_depth", "freenect_stop_depth", "freenect_start_video", "freenect_stop_video"):
        getattr(lib, name).argtypes = [vp]
    lib.freenect_process_events_timeout.argtypes = [vp, ctypes.POINTER(_Timeval)]
    return lib


class KinectV1:
    """One open Kinect v1 streaming 11-bit depth and/or RGB at 640x480, 30 Hz.

    Raises HardwareError with a one-line explanation when the library cannot be loaded, no Kinect is attached
    or a stream cannot be started."""

    def __init__(self, library: str = FREENECT_LIBRARY, device_index: int = 0, depth: bool = True,
                 rgb: bool = True):
        self._lib = _load(library)
        self._ctx = ctypes.c_void_p()
        self._dev = ctypes.c_void_p()
        self._depth: Optional[Tuple[np.ndarray, int]] = None
        self._rgb: Optional[Tuple[np.ndarray, int]] = None
        if self._lib.freenect_init(ctypes.byref(self._ctx), None) < 0:
            raise HardwareError("freenect_init failed (no USB access?); " + NO_KINECT_HINT)
        try:
            self._lib.freenect_select_subdevices(self._ctx, _DEVICE_CAMERA)
            count = self._lib.freenect_num_devices(self._ctx)
            if count <= device_index:
                raise HardwareError(f"no Kinect found at device index {device_index} ({max(count, 0)} attached); "
                                    + NO_KINECT_HINT)
            if self._lib.freenect_open_device(self._ctx, ctypes.byref(self._dev), device_index) < 0:
                raise HardwareError(f"cannot open Kinect {device_index} (in use by another program?)")
            self._callbacks = []   # keep the ctypes callbacks alive as long as the device
            if depth:
                self._depth_mode = self._start("depth", _DEPTH_11BIT, self._on_depth)
            if rgb:
                self._rgb_mode = self._start("video", _VIDEO_RGB, self._on_rgb)
            self._streams = (depth, rgb)
        except HardwareError:
            self.close()
            raise

    def _start(self, kind: str, fmt: int, handler) -> FrameMode:
        lib = self._lib
        mode = getattr(lib, f"freenect_find_{kind}_mode")(_RESOLUTION_MEDIUM, fmt)
        if not mode.is_valid:
            raise HardwareError(f"the Kinect offers no 640x480 {kind} mode in format {fmt}")
        if getattr(lib, f"freenect_set_{kind}_mode")(self._dev, mode) < 0:
            raise HardwareError(f"cannot set the Kinect's {kind} mode")
        callback = _FrameCallback(handler)
        self._callbacks.append(callback)
        getattr(lib, f"freenect_set_{kind}_callback")(self._dev, callback)
        if getattr(lib, f"freenect_start_{kind}")(self._dev) < 0:
            raise HardwareError(f"cannot start the Kinect's {kind} stream")
        return mode

    # The callbacks copy the frame at once: fakenect hands out its file buffer and frees it on return.
    def _on_depth(self, _dev, data, timestamp) -> None:
        mode = self._depth_mode
        buf = (ctypes.c_uint16 * (mode.width * mode.height)).from_address(data)
        self._depth = (np.ctypeslib.as_array(buf).reshape(mode.height, mode.width).copy(), int(timestamp))

    def _on_rgb(self, _dev, data, timestamp) -> None:
        mode = self._rgb_mode
        buf = (ctypes.c_uint8 * (mode.width * mode.height * 3)).from_address(data)
        self._rgb = (np.ctypeslib.as_array(buf).reshape(mode.height, mode.width, 3).copy(), int(timestamp))

    def process_events(self, timeout: float = 0.1) -> bool:
        """Let libfreenect deliver what has arrived, waiting at most ``timeout`` [s]; False when the stream has
        ended (a fakenect dump played to its end) or the device failed."""
        wait = _Timeval(int(timeout), int(round((timeout % 1.0) * 1e6)))
        return self._lib.freenect_process_events_timeout(self._ctx, ctypes.byref(wait)) >= 0

    def take_depth(self) -> Optional[Tuple[np.ndarray, int]]:
        """(raw 11-bit disparities uint16 HxW, device timestamp) of the newest depth frame, once; else None."""
        frame, self._depth = self._depth, None
        return frame

    def take_rgb(self) -> Optional[Tuple[np.ndarray, int]]:
        """(RGB uint8 HxWx3, device timestamp) of the newest colour frame, once; else None."""
        frame, self._rgb = self._rgb, None
        return frame

    def close(self) -> None:
        """Stop the streams and release the device and the library context (idempotent)."""
        if self._dev:
            depth, rgb = getattr(self, "_streams", (False, False))
            if depth:
                self._lib.freenect_stop_depth(self._dev)
            if rgb:
                self._lib.freenect_stop_video(self._dev)
            self._lib.freenect_close_device(self._dev)
            self._dev = ctypes.c_void_p()
        if self._ctx:
            self._lib.freenect_shutdown(self._ctx)
            self._ctx = ctypes.c_void_p()
