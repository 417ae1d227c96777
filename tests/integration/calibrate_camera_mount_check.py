#!/usr/bin/env python3
"""rostest node: calibrate_camera_mount, run on the simulated arm with a camera whose true place is known
(tool_as_hand.py sees the tool from there, 2 mm noise) while config/camera_mount.yaml says something else,
writes that true place: camera_link within 1 cm and 1 degree, residual printed, exit status 0."""
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np
import rospy
import rostest
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.config_loading import load_yaml_section


class CalibrationOnSimulation(unittest.TestCase):
    def test_finds_the_true_mount(self):
        true_xyz, true_rpy = (rospy.get_param("/tool_as_hand/true_xyz"), rospy.get_param("/tool_as_hand/true_rpy"))
        with tempfile.TemporaryDirectory() as directory:
            output = os.path.join(directory, "camera_mount.yaml")
            run = subprocess.run(["rosrun", "jaco_hand_teleop", "calibrate_camera_mount", f"_output:={output}"],
                                 capture_output=True, text=True, timeout=150)
            rospy.loginfo("calibrate_camera_mount said: %s", run.stdout.strip())
            self.assertEqual(run.returncode, 0, run.stdout + run.stderr)
            self.assertIn("residual rms", run.stdout)
            mount = load_yaml_section(output, "camera_mount")
        error = np.linalg.norm(np.subtract(mount["xyz"], true_xyz))
        angle = np.degrees((Rotation.from_euler("xyz", mount["rpy"]).inv()
                            * Rotation.from_euler("xyz", true_rpy)).magnitude())
        rospy.loginfo("calibrate_camera_mount: camera_link off by %.1f mm and %.2f deg", 1e3 * error, angle)
        self.assertLess(error, 0.01)
        self.assertLess(angle, 1.0)
        self.assertEqual(mount["parent_frame"], "j2n6s300_link_base")


if __name__ == "__main__":
    rospy.init_node("calibrate_camera_mount_check")
    rostest.rosrun("jaco_teleop_tests", "calibrate_camera_mount_check", CalibrationOnSimulation, sys.argv)
