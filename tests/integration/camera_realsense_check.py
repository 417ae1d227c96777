#!/usr/bin/env python3
"""rostest node: the realsense node, playing a recording of rendered frames in SR305 units (0.125 mm), publishes
those frames in order as 16UC1 millimetres (aligned to colour: identity extrinsics, so depth stays where it was),
with the recorded intrinsics in camera_info, at the recorded rate (the node paces a recording by its frames'
timestamps; played as fast as it can, it would be faster), and the mount's tf reaches its frame."""
import itertools
import sys
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from sensor_msgs.msg import CameraInfo, Image

from camera_realsense_recording import RECORDED_HZ
from camera_test_scenes import FRAMES_PER_SCENE, reference_frames


class RealSenseRecording(unittest.TestCase):
    def test_publishes_the_recording(self):
        refs = reference_frames()
        log = {"depth": [], "rgb": [], "info": []}

        def compared(msg):   # (stamp [s], best matching scene, its depth error p99 [mm], coverage, frame)
            self.assertEqual((msg.encoding, msg.width, msg.height, msg.step), ("16UC1", 640, 480, 1280))
            depth = np.frombuffer(msg.data, "<u2").reshape(480, 640).astype(int)
            errors, coverage = [], []
            for ref, _ in refs:
                both = (depth > 0) & (ref > 0)
                errors.append(np.percentile(np.abs(depth[both] - ref[both]), 99) if both.any() else 1e9)
                coverage.append(both.sum() / max(1, (ref > 0).sum()))
            best = int(np.argmin(errors))
            return msg.header.stamp.to_sec(), best, errors[best], coverage[best], msg.header.frame_id

        def rgb_is_rendered(msg):
            rgb = np.frombuffer(msg.data, np.uint8).reshape(480, 640, 3)
            return any(np.array_equal(rgb, ref) for _, ref in refs)

        # the messages are kept and compared after playback: comparing them as they come falls behind 30 Hz
        rospy.Subscriber("/camera/depth/image_raw", Image, log["depth"].append, queue_size=100)
        rospy.Subscriber("/camera/rgb/image_raw", Image, log["rgb"].append, queue_size=100)
        rospy.Subscriber("/camera/depth/camera_info", CameraInfo, lambda m: log["info"].append(m), queue_size=30)
        tf_buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(tf_buffer)
        deadline = rospy.get_time() + 70.0
        while not rospy.is_shutdown() and rospy.get_time() < deadline:   # until playback ends (1 s silence)
            if log["depth"] and rospy.get_time() - log["depth"][-1].header.stamp.to_sec() > 1.0:
                break
            rospy.sleep(0.05)
        depth = [compared(m) for m in log["depth"]]
        log["rgb"] = [rgb_is_rendered(m) for m in log["rgb"]]
        self.assertGreater(len(depth), 60, "too few depth frames")
        stamps = np.array([d[0] for d in depth])
        rate = (len(stamps) - 1) / (stamps[-1] - stamps[0])
        rospy.loginfo("realsense recording: %d depth frames at %.1f Hz (median interval %.1f ms), %d rgb frames, "
                      "depth error p99 <= %.0f mm, coverage >= %.3f", len(depth), rate,
                      1e3 * np.median(np.diff(stamps)), len(log["rgb"]), max(d[2] for d in depth),
                      min(d[3] for d in depth))
        self.assertLessEqual(max(d[2] for d in depth), 1, "depth differs from the rendered frame [mm]")
        self.assertGreater(min(d[3] for d in depth), 0.9, "alignment lost more than a border of the depth")
        scenes = [d[1] for d in depth]
        runs = [len(list(group)) for _, group in itertools.groupby(scenes)]
        self.assertGreaterEqual(len(runs), 3, "playback did not go through the scenes")
        self.assertEqual(runs[1:-1], [FRAMES_PER_SCENE] * (len(runs) - 2), "frames dropped or out of order")
        self.assertTrue(all(log["rgb"]) and len(log["rgb"]) > 60, "RGB frames missing or not the rendered ones")
        self.assertTrue(0.8 * RECORDED_HZ <= rate <= 1.1 * RECORDED_HZ,
                        f"depth rate {rate:.1f} Hz, recorded {RECORDED_HZ} Hz")
        frame = rospy.get_param("/realsense/frame_id")
        self.assertEqual({d[4] for d in depth}, {frame})
        self.assertGreaterEqual(len(log["info"]), len(depth) - 2, "camera_info missing for some depth frames")
        info = log["info"][-1]
        self.assertEqual((info.width, info.height, info.header.frame_id), (640, 480, frame))
        np.testing.assert_allclose([info.K[0], info.K[4], info.K[2], info.K[5]], [580.0, 580.0, 319.5, 239.5],
                                   rtol=1e-6)   # KINECT_V1_DEPTH, as recorded (float32 in the recording)
        tf_buffer.lookup_transform("camera_link", frame, rospy.Time(0), rospy.Duration(2.0))


if __name__ == "__main__":
    rospy.init_node("camera_realsense_check")
    rostest.rosrun("jaco_teleop_tests", "camera_realsense_check", RealSenseRecording, sys.argv)
