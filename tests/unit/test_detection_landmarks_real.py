"""The landmark detector (MediaPipe Hands + our geometry) on real photos and a real video (tests/data/hands_rgb,
labelled by a person): hands found, open/closed right, palm normals of palms that face the camera, and loose
per-frame time bounds (the figures are in bench/bench_landmarks.py). Also `detect_hand --detector landmarks`."""
import json
import math
import os
import subprocess
import sys
import time

import cv2
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.camera.webcam_calibration import calibration_from_fov
from jaco_hand_teleop.detection.landmark_detector import DEPTH_FROM_SIZE, LandmarkDetector
from jaco_hand_teleop.detection.landmark_detector_config import LandmarkDetectorConfig
from jaco_hand_teleop.detection.landmark_mediapipe import MediaPipeHands

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data"))
import hands_rgb_set  # noqa: E402  pylint: disable=wrong-import-position

TOOL = os.path.join(os.path.dirname(__file__), "..", "..", "src", "jaco_hand_teleop", "scripts", "detect_hand")
FOV = math.radians(60.0)
# palms that face the camera (palm creases visible): the one real cue to the normal's sign and the handedness
PALMS_FACING = ("handSrc.jpg", "hand_landmarker_android_app_src_androidTest_assets_test_video.mp4__f0151.jpg")


def _rgb(path):
    return cv2.cvtColor(cv2.imread(path, cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)


def _detect(detector, rgb):
    return detector.detect(rgb, calibration_from_fov(rgb.shape[1], rgb.shape[0], FOV).intrinsics, 0.0)


@pytest.fixture(scope="module")
def still_detector():
    model = MediaPipeHands(LandmarkDetectorConfig(), static_image=True)
    yield LandmarkDetector(LandmarkDetectorConfig(), model)
    model.close()


def test_photos_hands_found_and_open_or_closed_as_labelled(still_detector):
    walls, checked = [], 0
    for path, label in hands_rgb_set.labelled_images():
        rgb = _rgb(path)
        start = time.perf_counter()
        detection = _detect(still_detector, rgb)
        walls.append(time.perf_counter() - start)
        obs = detection.observation
        if label in ("open", "fist"):
            assert obs.present and obs.is_open == (label == "open"), os.path.basename(path)
            assert obs.open_confidence > 0.5 and detection.depth_source == DEPTH_FROM_SIZE
            checked += 1
        elif label == "no_hand":
            assert not obs.present, os.path.basename(path)
        elif label == "multiple":
            assert obs.present, os.path.basename(path)
    assert checked >= 13
    assert np.median(walls) < 0.5  # [s] loose: about 30-50 ms of CPU per photo (bench/bench_landmarks.py)


def test_palms_facing_the_camera_have_normals_towards_it(still_detector):
    for path, _ in hands_rgb_set.labelled_images():
        if path.endswith(PALMS_FACING):
            obs = _detect(still_detector, _rgb(path)).observation
            normal = Rotation.from_quat(obs.orientation).as_matrix()[:, 2]
            assert obs.present and normal[2] < -0.5, os.path.basename(path)


def test_video_in_tracking_mode_finds_the_hand_in_most_frames_and_agrees_with_still_mode(still_detector):
    model = MediaPipeHands(LandmarkDetectorConfig(), static_image=False)
    tracker = LandmarkDetector(LandmarkDetectorConfig(), model)
    frames = list(hands_rgb_set.video_frames("hand_landmarker"))
    walls, tracked = [], []
    for rgb in frames:
        start = time.perf_counter()
        tracked.append(_detect(tracker, rgb).observation)
        walls.append(time.perf_counter() - start)
    model.close()
    assert len(frames) == 202
    assert sum(o.present for o in tracked) >= 0.9 * len(frames)
    assert tracked[-1].present and tracked[-1].is_open  # the video ends on an open palm
    for i in range(0, len(frames), 40):  # spot checks against still-image mode on the same frame
        still = _detect(still_detector, frames[i]).observation
        if still.present and tracked[i].present:
            assert math.hypot(still.u - tracked[i].u, still.v - tracked[i].v) < 20.0
    assert np.median(walls) < 0.3  # [s] loose: about 10-30 ms of CPU per frame (bench/bench_landmarks.py)


def test_detect_hand_landmarks_prints_the_json_lines_of_the_depth_tool(tmp_path):
    images = dict((label, path) for path, label in hands_rgb_set.labelled_images())
    depth_png = str(tmp_path / "depth.png")
    cv2.imwrite(depth_png, np.zeros((48, 64), np.uint16))
    out = subprocess.run([sys.executable, TOOL, "--detector", "landmarks", images["open"], images["fist"],
                          images["no_hand"]], capture_output=True, text=True, check=True).stdout
    opened, fist, empty = (json.loads(line) for line in out.strip().splitlines())
    assert {"file", "present", "u", "v", "xyz", "open", "confidence"} <= set(opened)
    assert opened["present"] and opened["open"] is True and fist["present"] and fist["open"] is False
    assert opened["xyz"][2] > 0 and not empty["present"] and empty["file"] == images["no_hand"]
    result = subprocess.run([sys.executable, TOOL, "--detector", "landmarks", depth_png], capture_output=True,
                            text=True)
    assert result.returncode == 2 and len(result.stderr.strip().splitlines()) == 1 and "depth.png" in result.stderr
