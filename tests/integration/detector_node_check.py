#!/usr/bin/env python3
"""rostest node: feeds the hand_detector rendered depth frames with ground truth at 30 Hz, then bad frames."""
import sys
import time
import unittest

import numpy as np
import rospy
import rostest
from sensor_msgs.msg import CameraInfo, Image

from jaco_hand_teleop.camera.hand_scene import HandPose, Scene
from jaco_hand_teleop.camera.image_msgs import camera_info_msg, depth_image_msg, rgb_image_msg
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH
from jaco_hand_teleop.camera.renderer import render_scene
from jaco_hand_teleop.msg import HandObservation

FRAME = "camera_depth_optical_frame"
RATE = 30.0  # [Hz]


class DetectorNode(unittest.TestCase):
    def setUp(self):
        self.received = []
        rospy.Subscriber("/hand", HandObservation, lambda m: self.received.append((time.monotonic(), m)))
        self.depth_pub = rospy.Publisher("/camera/depth/image_raw", Image, queue_size=1)
        self.info_pub = rospy.Publisher("/camera/depth/camera_info", CameraInfo, queue_size=1, latch=True)
        deadline = time.monotonic() + 20.0
        while self.depth_pub.get_num_connections() == 0 and time.monotonic() < deadline:
            time.sleep(0.1)

    def _play(self, messages, seconds):
        rate, start, i = rospy.Rate(RATE), time.monotonic(), 0
        while time.monotonic() - start < seconds and not rospy.is_shutdown():
            stamp = rospy.get_time()
            self.info_pub.publish(camera_info_msg(KINECT_V1_DEPTH, stamp, FRAME))
            msg = messages[i % len(messages)]
            msg.header.stamp = rospy.Time.from_sec(stamp)
            self.depth_pub.publish(msg)
            i += 1
            rate.sleep()
        time.sleep(0.3)

    def test_hand_then_bad_frames(self):
        rng = np.random.default_rng(4)
        frames = [render_scene(Scene(hand=HandPose((0.03 * np.sin(k / 3.0), 0.0, 0.8), openness=1.0)),
                               KINECT_V1_DEPTH, rng, with_rgb=False) for k in range(10)]
        self._play([depth_image_msg(f.depth_mm, 0.0, FRAME) for f in frames], 4.0)
        hands = [m for _, m in self.received]
        self.assertGreater(len(hands), 60)
        found = [m for m in hands if m.present]
        self.assertGreater(len(found), 0.9 * len(hands))
        truth_z = frames[0].truth.position[2]
        self.assertLess(abs(np.median([m.palm.position.z for m in found]) - truth_z), 0.02)
        self.assertTrue(all(m.header.frame_id == FRAME for m in hands))
        times = [t for t, _ in self.received]
        rate = (len(times) - 1) / (times[-1] - times[0])
        rospy.loginfo("hand_detector /hand rate: %.1f Hz (input %.0f Hz)", rate, RATE)
        print(f"[detector_node] /hand rate {rate:.1f} Hz with {RATE:.0f} Hz input", file=sys.stderr)
        self.assertGreater(rate, 0.8 * RATE)

        bad = [rgb_image_msg(np.zeros((480, 640, 3), np.uint8), 0.0, FRAME),
               depth_image_msg(np.zeros((480, 640), np.uint16), 0.0, FRAME),
               depth_image_msg(np.zeros((240, 320), np.uint16), 0.0, FRAME)]
        for msg in bad:
            self.received = []
            self._play([msg], 1.0)
            self.assertGreater(len(self.received), 10, msg.encoding)
            self.assertTrue(all(not m.present for _, m in self.received))
        self.received = []
        self._play([depth_image_msg(frames[0].depth_mm, 0.0, FRAME)], 1.0)
        self.assertTrue(any(m.present for _, m in self.received))  # still alive and detecting


if __name__ == "__main__":
    rospy.init_node("detector_node_check")
    rostest.rosrun("jaco_teleop_tests", "detector_node", DetectorNode)
