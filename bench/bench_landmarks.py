"""Landmark hand detector (MediaPipe Hands 0.10.14 + our palm geometry) on the real photos and videos of
tests/data/hands_rgb/ (labels by a person; provenance and licences in its README.md).

    python3 bench/bench_landmarks.py [--videos-only | --photos-only]

Photos (still-image mode, each on its own): per label, hands found and open/closed right (labels open and fist;
a fist must read closed, an open hand open), ms per image. Videos: tracking mode (what the node runs) beside
still-image mode on the same frames (the baseline: a palm detection on every frame); hands found, how far
tracking's palm centre lies from still-image mode's [px], open/closed agreement, closed share, and the
frame-to-frame change of the depth from the palm size (no depth image; 60 deg field of view) [mm].
ms: wall clock per frame (median, p99) and the process CPU time per frame (MediaPipe runs threads of its own;
the CPU time is what a frame costs the machine, which other processes sharing the cores do not inflate)."""
import argparse
import math
import os
import sys
import time

import cv2
import numpy as np

from jaco_hand_teleop.camera.webcam_calibration import calibration_from_fov
from jaco_hand_teleop.config_loading import load_config, load_yaml_section
from jaco_hand_teleop.detection.landmark_detector import LandmarkDetector
from jaco_hand_teleop.detection.landmark_detector_config import LandmarkDetectorConfig
from jaco_hand_teleop.detection.landmark_mediapipe import MediaPipeHands

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests", "data"))
import hands_rgb_set  # noqa: E402  pylint: disable=wrong-import-position

CONFIG = os.path.join(HERE, "..", "config", "landmark_detector.yaml")
FOV = math.radians(60.0)  # [rad] the photos' and videos' cameras are unknown: the webcam default


def _config() -> LandmarkDetectorConfig:
    return load_config(LandmarkDetectorConfig, load_yaml_section(CONFIG, "landmark_detector"),
                       section="landmark_detector")


def _timed_detect(detector: LandmarkDetector, rgb: np.ndarray):
    """(detection, wall ms, CPU ms) of one detection at the default field of view."""
    intrinsics = calibration_from_fov(rgb.shape[1], rgb.shape[0], FOV).intrinsics
    wall, cpu = time.perf_counter(), time.process_time()
    detection = detector.detect(rgb, intrinsics, 0.0)
    return detection, 1000.0 * (time.perf_counter() - wall), 1000.0 * (time.process_time() - cpu)


def _ms(walls, cpus) -> str:
    return (f"wall median {np.median(walls):6.1f} ms, p99 {np.percentile(walls, 99):6.1f} ms; "
            f"CPU {np.median(cpus):6.1f} ms/frame")


def photos(cfg: LandmarkDetectorConfig) -> dict:
    """Per label: images, hands found, open/closed right (open and fist only), times."""
    model = MediaPipeHands(cfg, static_image=True)
    detector = LandmarkDetector(cfg, model)
    rows = {}
    for path, label in hands_rgb_set.labelled_images():
        rgb = cv2.cvtColor(cv2.imread(path, cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)
        detection, wall, cpu = _timed_detect(detector, rgb)
        row = rows.setdefault(label, {"images": 0, "found": 0, "state_right": 0, "walls": [], "cpus": []})
        obs = detection.observation
        row["images"] += 1
        row["found"] += int(obs.present)
        row["state_right"] += int(obs.present and label in ("open", "fist") and obs.is_open == (label == "open"))
        row["walls"].append(wall)
        row["cpus"].append(cpu)
    model.close()
    print("== photos (still-image mode, each image on its own)")
    for label in hands_rgb_set.LABELS:
        row = rows.get(label)
        if not row:
            continue
        state = (f", open/closed right {row['state_right']}/{row['images']}" if label in ("open", "fist") else "")
        print(f"{label:9s} {row['images']:2d} images: hand found in {row['found']:2d}{state}; "
              f"{_ms(row['walls'], row['cpus'])}")
    return rows


def _run_video(cfg, name: str, static_image: bool):
    model = MediaPipeHands(cfg, static_image=static_image)
    detector = LandmarkDetector(cfg, model)
    results = [_timed_detect(detector, rgb) for rgb in hands_rgb_set.video_frames(name)]
    model.close()
    return results


def videos(cfg: LandmarkDetectorConfig) -> dict:
    """Per video: tracking mode beside still-image mode."""
    print("== videos (tracking mode, as the node runs, beside still-image mode on the same frames)")
    summary = {}
    for name in hands_rgb_set.VIDEOS:
        capture = cv2.VideoCapture(hands_rgb_set.video_path(name))
        size = f"{int(capture.get(cv2.CAP_PROP_FRAME_WIDTH))}x{int(capture.get(cv2.CAP_PROP_FRAME_HEIGHT))}"
        capture.release()
        tracking = _run_video(cfg, name, static_image=False)
        still = _run_video(cfg, name, static_image=True)
        frames = len(tracking)
        found_t = [d.observation.present for d, _, _ in tracking]
        found_s = [d.observation.present for d, _, _ in still]
        both = [(t.observation, s.observation) for (t, _, _), (s, _, _) in zip(tracking, still)
                if t.observation.present and s.observation.present]
        offsets = [math.hypot(t.u - s.u, t.v - s.v) for t, s in both]
        state_agree = sum(t.is_open == s.is_open for t, s in both)
        closed = sum(not d.observation.is_open for d, _, _ in tracking if d.observation.present)
        z = [d.observation.position[2] for d, _, _ in tracking if d.observation.present]
        dz = 1000.0 * np.abs(np.diff(z)) if len(z) > 1 else np.zeros(1)
        print(f"{name} ({frames} frames, {size}):")
        print(f"  tracking: hand in {sum(found_t)}/{frames} frames, closed in {closed}; "
              f"{_ms([w for _, w, _ in tracking], [c for _, _, c in tracking])}")
        print(f"  still:    hand in {sum(found_s)}/{frames} frames; "
              f"{_ms([w for _, w, _ in still], [c for _, _, c in still])}")
        if both:
            print(f"  tracking vs still: palm centre {np.median(offsets):.1f} px median, "
                  f"{np.percentile(offsets, 90):.1f} px p90; open/closed agree {100.0 * state_agree / len(both):.1f} %; "
                  f"palm-size depth change frame to frame median {np.median(dz):.1f} mm, p90 {np.percentile(dz, 90):.1f} mm "
                  f"at depth median {1000.0 * np.median(z):.0f} mm")
        summary[name] = {"frames": frames, "found_tracking": sum(found_t), "found_still": sum(found_s),
                         "closed": closed, "tracking_ms": float(np.median([w for _, w, _ in tracking])),
                         "still_ms": float(np.median([w for _, w, _ in still]))}
    return summary


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--videos-only", action="store_true")
    parser.add_argument("--photos-only", action="store_true")
    args = parser.parse_args()
    cfg = _config()
    if not args.videos_only:
        photos(cfg)
    if not args.photos_only:
        videos(cfg)


if __name__ == "__main__":
    main()
