"""Image and CameraInfo messages decoded by hand (REP 118 depth: 16UC1, little-endian, row-major)."""
import numpy as np

from jaco_hand_teleop.camera.image_msgs import camera_info_msg, depth_image_msg, rgb_image_msg
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH


def test_depth_message_layout():
    depth = np.arange(12, dtype=np.uint16).reshape(3, 4) * 1000
    msg = depth_image_msg(depth, 12.5, "cam")
    assert (msg.encoding, msg.height, msg.width, msg.step, msg.is_bigendian) == ("16UC1", 3, 4, 8, 0)
    assert msg.data[2:4] == (1000).to_bytes(2, "little")
    assert msg.header.stamp.secs == 12 and msg.header.stamp.nsecs == 500000000 and msg.header.frame_id == "cam"


def test_rgb_message_layout():
    rgb = np.zeros((2, 3, 3), np.uint8)
    rgb[1, 2] = (10, 20, 30)
    msg = rgb_image_msg(rgb, 0.0, "cam")
    assert (msg.encoding, msg.step) == ("rgb8", 9)
    assert msg.data[9 + 6:9 + 9] == bytes([10, 20, 30])


def test_camera_info():
    msg = camera_info_msg(KINECT_V1_DEPTH, 1.0, "cam")
    assert (msg.width, msg.height, msg.distortion_model) == (640, 480, "plumb_bob")
    assert list(msg.K) == [580.0, 0.0, 319.5, 0.0, 580.0, 239.5, 0.0, 0.0, 1.0]
    assert list(msg.P)[:4] == [580.0, 0.0, 319.5, 0.0] and list(msg.D) == [0.0] * 5
