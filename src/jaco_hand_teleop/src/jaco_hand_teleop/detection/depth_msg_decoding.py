"""sensor_msgs/Image (16UC1 [mm], 32FC1 [m]) and CameraInfo to arrays and intrinsics (no rospy, no cv_bridge)."""
import numpy as np

from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics
from jaco_hand_teleop.detection.depth_image import InvalidDepthImage

DEPTH_ENCODINGS = {"16UC1": np.dtype("uint16"), "mono16": np.dtype("uint16"), "32FC1": np.dtype("float32")}


def depth_from_msg(msg) -> np.ndarray:
    """The depth array of an Image message: uint16 [mm] for 16UC1/mono16, float32 [m] for 32FC1.

    Raises InvalidDepthImage for another encoding or a data size that does not match width, height and step."""
    dtype = DEPTH_ENCODINGS.get(msg.encoding)
    if dtype is None:
        raise InvalidDepthImage(f"depth encoding {msg.encoding!r} is not supported, use one of "
                                + ", ".join(DEPTH_ENCODINGS))
    row_bytes = msg.width * dtype.itemsize
    if msg.width == 0 or msg.height == 0 or msg.step < row_bytes or len(msg.data) != msg.step * msg.height:
        raise InvalidDepthImage(f"depth image data is {len(msg.data)} bytes, expected {msg.height} rows of "
                                f"step {msg.step} >= {row_bytes} for {msg.width}x{msg.height} {msg.encoding}")
    rows = np.frombuffer(msg.data, np.uint8).reshape(msg.height, msg.step)[:, :row_bytes]
    order = ">" if msg.is_bigendian else "<"
    return np.ascontiguousarray(rows).view(dtype.newbyteorder(order)).astype(dtype, copy=False)


def intrinsics_from_camera_info(msg) -> CameraIntrinsics:
    """Pinhole intrinsics of a CameraInfo message (its K matrix); raises InvalidDepthImage when unusable."""
    k = list(msg.K)
    try:
        return CameraIntrinsics(width=int(msg.width), height=int(msg.height), fx=float(k[0]), fy=float(k[4]),
                                cx=float(k[2]), cy=float(k[5]))
    except (ValueError, IndexError) as exc:
        raise InvalidDepthImage(f"camera_info is unusable: {exc}") from None
