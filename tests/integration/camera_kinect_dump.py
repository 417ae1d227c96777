#!/usr/bin/env python3
"""launch-prefix for the kinect node under rostest: writes a fakenect dump of the camera test scenes into a
temporary directory, runs the command it is given with FAKENECT_PATH set to it, and removes the dump after."""
import os
import shutil
import sys
import tempfile

from camera_test_scenes import FRAMES, RATE_HZ, reference_frames, scene_of_frame
from child_process import run_forwarding_signals
from jaco_hand_teleop.camera.fakenect_dump import write_fakenect_dump


def main() -> int:
    directory = tempfile.mkdtemp(prefix="fakenect_dump_")
    try:
        refs = reference_frames()
        write_fakenect_dump(directory, ((i / RATE_HZ,) + refs[scene_of_frame(i)] for i in range(FRAMES)))
        return run_forwarding_signals(sys.argv[1:], env=dict(os.environ, FAKENECT_PATH=directory))
    finally:
        shutil.rmtree(directory, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
