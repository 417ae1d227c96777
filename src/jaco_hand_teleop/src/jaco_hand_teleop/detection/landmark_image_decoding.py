"""sensor_msgs/Image colour frames (rgb8, bgr8, rgba8, bgra8) to RGB arrays (no rospy, no cv_bridge)."""
import numpy as np

CHANNEL_ORDERS = {"rgb8": (0, 1, 2), "bgr8": (2, 1, 0), "rgba8": (0, 1, 2), "bgra8": (2, 1, 0)}


class InvalidColourImage(ValueError):
    """An Image message that is not a colour image this detector reads."""


def rgb_from_msg(msg) -> np.ndarray:
    """HxWx3 uint8 RGB array of a colour Image message; InvalidColourImage for another encoding or a data size
    that does not match width, height and step."""
    order = CHANNEL_ORDERS.get(msg.encoding)
    if order is None:
        raise InvalidColourImage(f"colour encoding {msg.encoding!r} is not supported, use one of "
                                 + ", ".join(CHANNEL_ORDERS))
    channels = 4 if msg.encoding.endswith("a8") else 3
    row_bytes = msg.width * channels
    if msg.width == 0 or msg.height == 0 or msg.step < row_bytes or len(msg.data) != msg.step * msg.height:
        raise InvalidColourImage(f"colour image data is {len(msg.data)} bytes, expected {msg.height} rows of "
                                 f"step {msg.step} >= {row_bytes} for {msg.width}x{msg.height} {msg.encoding}")
    rows = np.frombuffer(msg.data, np.uint8).reshape(msg.height, msg.step)[:, :row_bytes]
    pixels = rows.reshape(msg.height, msg.width, channels)
    return np.ascontiguousarray(pixels[:, :, list(order)])
