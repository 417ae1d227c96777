"""The real hand photos and videos of tests/data/hands_rgb/ (copied from the project's shared data; provenance and
licences in its README.md and labels.csv): labelled images and the videos, for the landmark detector's tests and
bench/bench_landmarks.py."""
import csv
import os
from typing import Iterator, List, Tuple

import cv2
import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "hands_rgb")
LABELS = ("open", "fist", "other", "multiple", "no_hand")
# short names of the three videos (README.md says what each shows)
VIDEOS = {
    "hand_landmarker": "google-ai-edge+mediapipe-samples__examples_hand_landmarker_android_app_src_androidTest_"
                       "assets_test_video.mp4",
    "thumbs_up": "google-ai-edge+mediapipe-samples__examples_gesture_recognizer_android_app_src_androidTest_"
                 "assets_test_video.mp4",
    "asl_fingerspelling": "tensorflow+tfjs-models__hand-pose-detection_test_data_asl_hand.25fps.mp4",
}


def labelled_images() -> List[Tuple[str, str]]:
    """(path, label) of every photo, label one of LABELS."""
    with open(os.path.join(ROOT, "labels.csv"), newline="", encoding="utf-8") as stream:
        return [(os.path.join(ROOT, "images", row["file"]), row["label"]) for row in csv.DictReader(stream)]


def video_path(name: str) -> str:
    """Path of the video with short name ``name`` (a key of VIDEOS)."""
    return os.path.join(ROOT, "videos", VIDEOS[name])


def video_frames(name: str) -> Iterator[np.ndarray]:
    """The frames of a video as HxWx3 uint8 RGB images, in order."""
    capture = cv2.VideoCapture(video_path(name))
    try:
        while True:
            ok, bgr = capture.read()
            if not ok:
                return
            yield cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
    finally:
        capture.release()
