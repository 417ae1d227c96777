#!/usr/bin/env python3
"""rostest node: the webcam node plays a hand video at its 25 Hz into the landmark detector; checks the camera
topics and /hand (arrives, image's frame_id and stamp, hand present in most messages, open at the video's open
palm, image-to-/hand latency)."""
import sys
import time
import unittest

import rospy
import rostest
from sensor_msgs.msg import CameraInfo, Image

from jaco_hand_teleop.msg import HandObservation

LISTEN = 12.0  # [s] after the first /hand (the video is 8 s long and loops)


class WebcamLandmarks(unittest.TestCase):
    def test_video_to_hand(self):
        images, infos, hands = [], [], []
        rospy.Subscriber("/camera/rgb/image_raw", Image, lambda m: images.append((time.monotonic(), m.header)),
                         queue_size=50)
        rospy.Subscriber("/camera/rgb/camera_info", CameraInfo, infos.append, queue_size=50)
        ages = []  # [s] image stamp to /hand arrival (webcam and detector on the same clock)
        rospy.Subscriber("/hand", HandObservation, lambda m: (hands.append((time.monotonic(), m)),
                                                              ages.append(rospy.get_time() - m.header.stamp.to_sec())),
                         queue_size=50)
        deadline = time.monotonic() + 60.0  # the model loads in a few seconds on a busy machine
        while not hands and time.monotonic() < deadline:
            time.sleep(0.1)
        self.assertTrue(hands, "no /hand within 60 s")
        start = time.monotonic()
        time.sleep(LISTEN)
        window = [m for t, m in hands if t >= start]
        frames = [h for t, h in images if t >= start]
        image_rate = len(frames) / LISTEN
        hand_rate = len(window) / LISTEN
        present = sum(m.present for m in window)
        latency = sorted(ages[-len(window):])
        print(f"[webcam_landmarks] /camera/rgb/image_raw {image_rate:.1f} Hz, /hand {hand_rate:.1f} Hz, "
              f"hand present in {present}/{len(window)}; image -> /hand median {1000 * latency[len(latency) // 2]:.0f} "
              f"ms, p90 {1000 * latency[int(0.9 * (len(latency) - 1))]:.0f} ms", file=sys.stderr)
        self.assertLess(latency[len(latency) // 2], 0.5)  # loose: the newest frame is detected, none queue up
        self.assertGreater(image_rate, 15.0)  # the file's 25 Hz (loose: a busy machine slows the player)
        self.assertTrue(infos and infos[-1].width == 640 and infos[-1].height == 360 and infos[-1].K[0] > 0)
        self.assertTrue(all(h.frame_id == "camera_rgb_optical_frame" for h in frames))
        self.assertGreater(hand_rate, 2.0)  # loose: the detector drops frames it cannot keep up with
        self.assertTrue(all(m.header.frame_id == "camera_rgb_optical_frame" for m in window))
        self.assertGreater(present, 0.8 * len(window))
        stamps = {h.stamp for h in frames}
        self.assertGreater(sum(m.header.stamp in stamps for m in window), 0.9 * len(window))  # an image's stamp
        self.assertTrue(any(m.present and m.open and m.palm.position.z > 0 for m in window))


if __name__ == "__main__":
    rospy.init_node("webcam_landmarks_check")
    rostest.rosrun("jaco_teleop_tests", "webcam_landmarks", WebcamLandmarks)
