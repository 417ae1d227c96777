#!/usr/bin/env python3
"""launch-prefix for the realsense node under rostest: writes a librealsense recording of the camera test scenes
(depth in an SR305's 0.125 mm units, RGB, at RECORDED_HZ; written through pyrealsense2's software device, which
takes the recording's 9 s) into a temporary directory, runs the node it is given with bag:= on it, and removes it
after. 10 Hz rather than a camera's 30: on the shared 2-core machine the node publishes 640x480 depth and RGB at
13-30 Hz (measured under load), so only a rate it can keep shows whether it keeps the recorded pace."""
import os
import shutil
import sys
import tempfile

import numpy as np

from camera_test_scenes import FRAMES, reference_frames, scene_of_frame
from child_process import run_forwarding_signals
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH
from jaco_hand_teleop.camera.realsense_recording import write_recording

SR305_DEPTH_UNIT = 0.000125   # [m] per count
RECORDED_HZ = 10             # [Hz]


def main() -> int:
    directory = tempfile.mkdtemp(prefix="realsense_recording_")
    try:
        refs = [((depth.astype(np.uint32) * 8).astype(np.uint16), rgb) for depth, rgb in reference_frames()]
        path = os.path.join(directory, "scenes.db3")
        write_recording(path, (refs[scene_of_frame(i)] for i in range(FRAMES)), KINECT_V1_DEPTH, SR305_DEPTH_UNIT,
                        RECORDED_HZ)
        return run_forwarding_signals(sys.argv[1:] + [f"_bag:={path}"])
    finally:
        shutil.rmtree(directory, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
