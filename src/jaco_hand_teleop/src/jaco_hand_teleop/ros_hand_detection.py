"""Detect the hand in a depth array and publish it on /hand (and the debug image): what the hand_detector node
does per frame, shared with the synthetic camera when it runs the detector in its own process (no image
serialisation, no wait in a socket)."""
import genpy
import rospy
from sensor_msgs.msg import Image

from jaco_hand_teleop.camera.image_msgs import rgb_image_msg
from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics
from jaco_hand_teleop.detection.debug_image import debug_image
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.hand_detector import HandDetector
from jaco_hand_teleop.hand_msg_conversion import to_msg
from jaco_hand_teleop.hand_observation import HandObservation
from jaco_hand_teleop.msg import HandObservation as HandObservationMsg

WARN_PERIOD = 5.0  # [s] between repeated warnings about bad frames


class RosHandDetection:
    """Publishes one HandObservation on /hand per depth frame (no hand when the frame cannot be used) and, while
    someone listens, an annotated rgb8 image on ``debug_topic``."""

    def __init__(self, cfg: DetectorConfig, debug_topic: str = "~debug_image"):
        self.cfg = cfg
        self.detector = None
        self.hand_pub = rospy.Publisher("/hand", HandObservationMsg, queue_size=1)
        self.debug_pub = rospy.Publisher(debug_topic, Image, queue_size=1)

    def set_intrinsics(self, intrinsics: CameraIntrinsics) -> None:
        if self.detector is None or self.detector.intrinsics != intrinsics:
            self.detector = HandDetector(intrinsics, self.cfg)

    def publish_absent(self, stamp: genpy.Time, frame_id: str) -> None:
        self.hand_pub.publish(to_msg(HandObservation.absent(stamp.to_sec()), frame_id, stamp))

    def process(self, depth, stamp: genpy.Time, frame_id: str) -> None:
        """Detect in ``depth`` (uint16 [mm] or float32 [m] HxW) taken at ``stamp`` and publish the result."""
        if self.detector is None:
            rospy.logwarn_throttle(WARN_PERIOD, "no camera_info received yet: reporting no hand")
            self.publish_absent(stamp, frame_id)
            return
        try:
            detection = self.detector.detect(depth, stamp.to_sec())
        except Exception as exc:  # never crash on a frame: report no hand and say why
            rospy.logerr_throttle(WARN_PERIOD, f"detector failed on a frame ({type(exc).__name__}: {exc}); "
                                  "reporting no hand")
            self.publish_absent(stamp, frame_id)
            return
        if detection.status in ("invalid image", "no depth"):
            rospy.logwarn_throttle(WARN_PERIOD, f"bad depth frame ({detection.status}): {detection.message}; "
                                   "reporting no hand")
        self.hand_pub.publish(to_msg(detection.observation, frame_id, stamp))
        if self.debug_pub.get_num_connections() > 0 and detection.status != "invalid image":
            self.debug_pub.publish(rgb_image_msg(debug_image(depth, detection, self.detector.intrinsics),
                                                 stamp.to_sec(), frame_id))
