"""Calibrate the detector's palm offsets and open/closed threshold on synthetic scenes (never the benchmark's seed).

    python3 bench/calibrate_detector.py [--seeds 7 8] [--frames 500]

For every frame where the detector finds the hand it measures how far the true palm centre lies behind the mean
visible point of the detected palm disc along the viewing ray, and the hand's reach; it prints the median offsets
of open hands and fists and the reach threshold that best separates them, as YAML lines for config/detector.yaml. The benchmark (bench_detector.py) uses seed 2026, which this tool refuses."""
import argparse
import os

import cv2
import numpy as np

from jaco_hand_teleop.camera.hand_scene import random_scene
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH
from jaco_hand_teleop.camera.renderer import render_scene
from jaco_hand_teleop.config_loading import load_config, load_yaml_section
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.hand_detector import HandDetector

CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "config", "detector.yaml")
BENCH_SEED = 2026
WRONG_OBJECT = 0.06  # [m] detections farther than this from the truth are not the hand: left out


def measure(seeds, frames: int, cfg: DetectorConfig):
    """Per detected hand: (is_open truth, offset along the viewing ray [m], reach [m])."""
    detector = HandDetector(KINECT_V1_DEPTH, cfg)
    rows = []
    for seed in seeds:
        rng = np.random.default_rng(seed)
        for _ in range(frames):
            frame = render_scene(random_scene(rng), KINECT_V1_DEPTH, rng, with_rgb=False)
            detector.reset()
            det = detector.detect(frame.depth_mm, 0.0)
            truth = frame.truth
            if not (truth.present and det.observation.present):
                continue
            if np.linalg.norm(det.observation.position - truth.position) > WRONG_OBJECT:
                continue
            centroid = det.pose.disc_centroid
            offset = float((truth.position - centroid) @ centroid) / float(np.linalg.norm(centroid))
            rows.append((truth.is_open, offset, det.openness.reach))
    return np.array(rows, float)


def best_threshold(reach: np.ndarray, is_open: np.ndarray) -> float:
    """Reach [m] that classifies the most samples correctly (open above it)."""
    candidates = np.sort(reach)
    accuracy = [np.mean((reach > t) == is_open) for t in candidates]
    return float(candidates[int(np.argmax(accuracy))])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[7, 8])
    parser.add_argument("--frames", type=int, default=500)
    args = parser.parse_args()
    if BENCH_SEED in args.seeds:
        parser.error(f"seed {BENCH_SEED} is the benchmark's: calibrate on other seeds")
    cv2.setNumThreads(1)
    cfg = load_config(DetectorConfig, load_yaml_section(CONFIG, "hand_detector"), section="hand_detector")
    rows = measure(args.seeds, args.frames, cfg)
    is_open = rows[:, 0] > 0.5
    print(f"{len(rows)} hands found within {1000 * WRONG_OBJECT:.0f} mm ({np.count_nonzero(is_open)} open)")
    for name, select in (("open", is_open), ("closed", ~is_open)):
        print(f"  palm_offset_{name}: {np.median(rows[select, 1]):.4f}")
    threshold = best_threshold(rows[:, 2], is_open)
    accuracy = np.mean((rows[:, 2] > threshold) == is_open)
    print(f"  open_reach: {threshold:.4f}   # {100 * accuracy:.1f} % of these hands classified right")


if __name__ == "__main__":
    main()
