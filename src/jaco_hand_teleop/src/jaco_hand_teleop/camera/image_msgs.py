"""sensor_msgs for camera frames: 16UC1 depth [mm], rgb8 colour and CameraInfo (no rospy, no cv_bridge)."""
import genpy
import numpy as np
from sensor_msgs.msg import CameraInfo, Image

from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics


def _image(array: np.ndarray, encoding: str, stamp: float, frame_id: str) -> Image:
    msg = Image()
    msg.header.stamp = genpy.Time.from_sec(max(0.0, stamp))
    msg.header.frame_id = frame_id
    msg.height, msg.width = array.shape[:2]
    msg.encoding = encoding
    msg.is_bigendian = 0
    msg.step = array.shape[1] * array.itemsize * (array.shape[2] if array.ndim == 3 else 1)
    msg.data = np.ascontiguousarray(array).astype(array.dtype.newbyteorder("<"), copy=False).tobytes()
    return msg


def depth_image_msg(depth_mm: np.ndarray, stamp: float, frame_id: str) -> Image:
    """16UC1 image of ``depth_mm`` (uint16 HxW [mm], 0 = no reading) stamped ``stamp`` [s]."""
    return _image(np.asarray(depth_mm, np.uint16), "16UC1", stamp, frame_id)


def rgb_image_msg(rgb: np.ndarray, stamp: float, frame_id: str) -> Image:
    """rgb8 image of ``rgb`` (uint8 HxWx3) stamped ``stamp`` [s]."""
    return _image(np.asarray(rgb, np.uint8), "rgb8", stamp, frame_id)


def camera_info_msg(intrinsics: CameraIntrinsics, stamp: float, frame_id: str) -> CameraInfo:
    """CameraInfo of an undistorted pinhole camera (plumb_bob, zero distortion)."""
    k = intrinsics
    msg = CameraInfo()
    msg.header.stamp = genpy.Time.from_sec(max(0.0, stamp))
    msg.header.frame_id = frame_id
    msg.width, msg.height = k.width, k.height
    msg.distortion_model = "plumb_bob"
    msg.D = [0.0] * 5
    msg.K = [k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0]
    msg.R = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    msg.P = [k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0]
    return msg
