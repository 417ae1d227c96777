#!/usr/bin/env python3
"""rostest node: the kinect node, playing back a fakenect dump of rendered frames, publishes every one of those
frames in order (depth to the millimetre after the disparity round trip, RGB exactly) at the playback rate, and
places the RGB camera in the depth camera's frame by tf as config/kinect.yaml says.

fakenect paces playback with sleeps whose wake-up delays it does not make up for, so on a loaded machine it
plays a 30 Hz dump at 24-30 Hz by itself (measured); the rate bound below allows for that, the frame order and
count check that the node keeps up."""
import itertools
import sys
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from sensor_msgs.msg import CameraInfo, Image

from camera_test_scenes import FRAMES_PER_SCENE, RATE_HZ, reference_frames


class KinectOnFakenect(unittest.TestCase):
    def test_publishes_the_dump(self):
        refs = reference_frames()
        log = {"depth": [], "rgb": [], "info": []}

        def on_depth(msg):
            self.assertEqual((msg.encoding, msg.width, msg.height, msg.step), ("16UC1", 640, 480, 1280))
            depth = np.frombuffer(msg.data, "<u2").reshape(480, 640)
            errors = [int(np.abs(depth.astype(int) - ref.astype(int)).max()) for ref, _ in refs]
            log["depth"].append((msg.header.stamp.to_sec(), int(np.argmin(errors)), min(errors)))

        def on_rgb(msg):
            log["rgb_frame"] = msg.header.frame_id
            rgb = np.frombuffer(msg.data, np.uint8).reshape(480, 640, 3)
            log["rgb"].append(any(np.array_equal(rgb, ref) for _, ref in refs))

        rospy.Subscriber("/camera/depth/image_raw", Image, on_depth, queue_size=30)
        rospy.Subscriber("/camera/rgb/image_raw", Image, on_rgb, queue_size=30)
        rospy.Subscriber("/camera/depth/camera_info", CameraInfo, lambda m: log["info"].append(m), queue_size=30)
        tf_buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(tf_buffer)
        deadline = rospy.get_time() + 40.0
        while not rospy.is_shutdown() and rospy.get_time() < deadline:   # until playback ends (1 s silence)
            if log["depth"] and rospy.get_time() - log["depth"][-1][0] > 1.0:
                break
            rospy.sleep(0.05)
        depth = log["depth"]
        self.assertGreater(len(depth), 45, "too few depth frames")
        stamps = np.array([t for t, _, _ in depth])
        rate = (len(stamps) - 1) / (stamps[-1] - stamps[0])
        rospy.loginfo("kinect on fakenect: %d depth frames at %.1f Hz (median interval %.1f ms), %d rgb frames",
                      len(depth), rate, 1e3 * np.median(np.diff(stamps)), len(log["rgb"]))
        self.assertLessEqual(max(err for _, _, err in depth), 1, "depth differs from the rendered frame [mm]")
        scenes = [scene for _, scene, _ in depth]
        runs = [len(list(group)) for _, group in itertools.groupby(scenes)]
        self.assertGreaterEqual(len(runs), 3, "playback did not go through the scenes")
        self.assertEqual(runs[1:-1], [FRAMES_PER_SCENE] * (len(runs) - 2), "frames dropped or out of order")
        self.assertTrue(all(log["rgb"]) and len(log["rgb"]) > 30, "RGB frames missing or not the rendered ones")
        self.assertTrue(20.0 <= rate <= 1.1 * RATE_HZ, f"depth rate {rate:.1f} Hz, want 20 .. {1.1 * RATE_HZ} Hz")
        rgb_frame = rospy.get_param("/kinect/rgb_frame_id")
        self.assertEqual(log["rgb_frame"], rgb_frame)
        t = tf_buffer.lookup_transform(rospy.get_param("/kinect/frame_id"), rgb_frame, rospy.Time(0),
                                       rospy.Duration(2.0)).transform
        np.testing.assert_allclose([t.translation.x, t.translation.y, t.translation.z],
                                   rospy.get_param("/kinect/rgb_in_depth"), atol=1e-9)
        np.testing.assert_allclose([t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w], [0, 0, 0, 1], atol=1e-9)
        info = log["info"][-1]
        self.assertEqual((info.width, info.height, info.K[0], info.header.frame_id),
                         (640, 480, 580.0, "camera_depth_optical_frame"))


if __name__ == "__main__":
    rospy.init_node("camera_kinect_check")
    rostest.rosrun("jaco_teleop_tests", "camera_kinect_check", KinectOnFakenect, sys.argv)
