#!/usr/bin/env python3
"""rostest node: the synthetic camera publishes consistent depth, RGB, camera_info and ground truth at 30 Hz,
and the truth agrees with the depth image: the palm surface is PALM_HALF_THICKNESS in front of the palm centre."""
import sys
import unittest

import numpy as np
import rospy
import rostest
from sensor_msgs.msg import CameraInfo, Image

from jaco_hand_teleop.camera.hand_model import PALM_HALF_THICKNESS
from jaco_hand_teleop.msg import HandObservation

FX, CX, CY = 580.0, 319.5, 239.5   # the Kinect v1 depth camera, written out


class SyntheticCamera(unittest.TestCase):
    def test_streams(self):
        log = {"depth": {}, "rgb": 0, "info": [], "truth": {}}

        def on_depth(msg):
            log["depth"][msg.header.stamp.to_sec()] = msg

        rospy.Subscriber("/camera/depth/image_raw", Image, on_depth, queue_size=30)
        rospy.Subscriber("/camera/rgb/image_raw", Image, lambda m: log.__setitem__("rgb", log["rgb"] + 1),
                         queue_size=30)
        rospy.Subscriber("/camera/depth/camera_info", CameraInfo, lambda m: log["info"].append(m), queue_size=30)
        rospy.Subscriber("/camera/hand_truth", HandObservation,
                         lambda m: log["truth"].__setitem__(m.header.stamp.to_sec(), m), queue_size=30)
        while not rospy.is_shutdown() and not log["depth"]:
            rospy.sleep(0.05)
        rospy.sleep(1.0)                                    # warm-up
        first = len(log["depth"])
        start = rospy.get_time()
        duration = float(rospy.get_param("~duration", 5.0))
        rospy.sleep(duration)
        depths, truths = dict(log["depth"]), dict(log["truth"])   # snapshots: the callbacks keep adding
        stamps = np.array(sorted(depths))
        rate = (len(stamps) - first) / (rospy.get_time() - start)
        rospy.loginfo("synthetic camera: %.1f Hz over %.1f s (median interval %.1f ms, p99 %.1f ms), %d rgb, %d truth",
                      rate, duration, 1e3 * np.median(np.diff(stamps)), 1e3 * np.percentile(np.diff(stamps), 99),
                      log["rgb"], len(truths))
        msg = depths[stamps[-1]]
        self.assertEqual((msg.encoding, msg.width, msg.height, msg.step, msg.header.frame_id),
                         ("16UC1", 640, 480, 1280, "camera_depth_optical_frame"))
        info = log["info"][-1]
        self.assertEqual(list(info.K), [FX, 0.0, CX, 0.0, FX, CY, 0.0, 0.0, 1.0])
        self.assertGreater(log["rgb"], 0.8 * len(stamps))
        checked = 0
        for stamp, truth in truths.items():
            if not truth.present or stamp not in depths:
                continue
            depth = np.frombuffer(depths[stamp].data, "<u2").reshape(480, 640)
            patch = depth[truth.v - 2:truth.v + 3, truth.u - 2:truth.u + 3]
            valid = patch[patch > 0]
            if truth.open and valid.size:   # an open palm facing the camera: its surface is at the palm centre pixel
                self.assertAlmostEqual(np.median(valid) / 1000.0, truth.palm.position.z - PALM_HALF_THICKNESS,
                                       delta=0.006)
                self.assertAlmostEqual(FX * truth.palm.position.x / truth.palm.position.z + CX, truth.u, delta=0.6)
                checked += 1
        self.assertGreater(checked, 10, "too few frames with an open hand to check against the truth")
        # the node keeps a 30 Hz schedule: the median frame interval is 33 ms; the mean rate may sag when the
        # machine's cores are busy with other work (speed itself is measured in bench/bench_camera.py)
        median_interval = float(np.median(np.diff(stamps)))
        self.assertAlmostEqual(median_interval, 1.0 / 30.0, delta=0.004, msg="not a 30 Hz schedule")
        self.assertGreaterEqual(rate, 20.0, f"synthetic camera at {rate:.1f} Hz, want 30")


if __name__ == "__main__":
    rospy.init_node("camera_synthetic_check")
    rostest.rosrun("jaco_teleop_tests", "camera_synthetic_check", SyntheticCamera, sys.argv)
