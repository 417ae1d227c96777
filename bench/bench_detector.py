"""Hand detector benchmark: ours vs ours without its learned models (the rules alone) and the plain baseline
(nearest blob + distance transform + convexity defects), on one fixed synthetic set, in the same run, on one core.

    python3 bench/bench_detector.py [--frames 1000] [--seed 2026]

The set comes from the synthetic camera's random_scene (distance 0.5-1.2 m, palm tilt up to +/-40 deg about each
axis, open and closed, forearm down/back or up to 45 deg towards the camera, torso 0.05-0.6 m behind the palm,
10 % of palms within 25 px of the border, 10 % hand-absent scenes). The detector's calibration used seeds 7 and
8 (bench/calibrate_detector.py) and its learned models seeds 7, 8 and 100-134 (bench/train_detector_models.py);
the default seed here is none of them. Each frame is detected on its own
(tracking off); a second part times a smoothly moving hand with tracking against the same frames with full
searches. ms/frame is the CPU time of the detecting thread (time.thread_time: the cost on one core, which other
processes sharing the core do not inflate); the wall-clock median is printed beside it."""
import argparse
import os
import time
from dataclasses import replace

import cv2
import numpy as np
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.camera.hand_scene import HandPose, Scene, random_scene
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH
from jaco_hand_teleop.camera.renderer import render_scene
from jaco_hand_teleop.config_loading import load_config, load_yaml_section
from jaco_hand_teleop.detection.baseline_detector import BaselineDetector
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.hand_detector import HandDetector

CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "config", "detector.yaml")


def _frames(count: int, seed: int):
    rng = np.random.default_rng(seed)
    return [render_scene(random_scene(rng), KINECT_V1_DEPTH, rng, with_rgb=False) for _ in range(count)]


def _score(frames, detect):
    errors, angles, correct_open, times, walls = [], [], [], [], []
    hits = misses = false_pos = true_neg = 0
    for i, frame in enumerate(frames):
        start, wall = time.thread_time(), time.perf_counter()
        obs = detect(frame.depth_mm, float(i))
        times.append(time.thread_time() - start)
        walls.append(time.perf_counter() - wall)
        truth = frame.truth
        if truth.present and obs.present:
            hits += 1
            errors.append(1000.0 * np.linalg.norm(obs.position - truth.position))
            correct_open.append(obs.is_open == truth.is_open)
            if obs.orientation_confidence > 0:
                relative = Rotation.from_quat(obs.orientation).inv() * Rotation.from_quat(truth.orientation)
                angles.append(np.degrees(relative.magnitude()))
        elif truth.present:
            misses += 1
        elif obs.present:
            false_pos += 1
        else:
            true_neg += 1
    ms = 1000.0 * np.array(times)
    return {"palm error median [mm]": np.median(errors), "palm error p90 [mm]": np.percentile(errors, 90),
            "orientation error median [deg]": np.median(angles) if angles else float("nan"),
            "open/closed accuracy [%]": 100.0 * np.mean(correct_open),
            "recall [%]": 100.0 * hits / max(1, hits + misses),
            "false positives [%]": 100.0 * false_pos / max(1, false_pos + true_neg),
            "ms/frame median": np.median(ms), "ms/frame p99": np.percentile(ms, 99),
            "ms/frame median, wall clock": 1000.0 * np.median(walls)}, (hits + misses, false_pos + true_neg)


def _moving_hand_timing(detector: HandDetector, frames: int = 150):
    """ms/frame (median) with tracking and with a full search on every frame, for a hand sweeping at 0.5 m/s."""
    rng = np.random.default_rng(1)
    depths = [render_scene(Scene(hand=HandPose((-0.15 + 0.3 * i / frames, 0.0, 0.8 + 0.1 * np.sin(i / 20.0)))),
                           KINECT_V1_DEPTH, rng, with_rgb=False).depth_mm for i in range(frames)]
    result = {}
    for name, reset in (("tracking", False), ("full search", True)):
        detector.reset()
        times, tracked = [], 0
        for i, depth in enumerate(depths):
            if reset:
                detector.reset()
            start = time.thread_time()
            det = detector.detect(depth, i / 30.0)
            times.append(time.thread_time() - start)
            tracked += det.tracked
        result[name] = (1000.0 * np.median(times), tracked)
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--frames", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=2026)
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    cv2.setNumThreads(1)
    cfg = load_config(DetectorConfig, load_yaml_section(CONFIG, "hand_detector"), section="hand_detector")
    print(f"rendering {args.frames} frames (seed {args.seed}) ...", flush=True)
    frames = _frames(args.frames, args.seed)

    def single_frames(detector: HandDetector):
        def detect(depth, stamp):
            detector.reset()
            return detector.detect(depth, stamp).observation
        return detect

    ours_result, (with_hand, without) = _score(frames, single_frames(HandDetector(KINECT_V1_DEPTH, cfg)))
    rules_cfg = replace(cfg, palm_model="none", openness_model="none")
    rules_result, _ = _score(frames, single_frames(HandDetector(KINECT_V1_DEPTH, rules_cfg)))
    base_result, _ = _score(frames, BaselineDetector(KINECT_V1_DEPTH, cfg).detect)
    print(f"\n{with_hand} frames with a hand in view, {without} without (one core)\n")
    print(f"| {'metric':32s} | {'ours':>9s} | {'rules':>9s} | {'baseline':>9s} | goal |")
    print(f"|{'-' * 34}|{'-' * 11}|{'-' * 11}|{'-' * 11}|------|")
    goals = {"palm error median [mm]": "<= 10", "palm error p90 [mm]": "<= 25", "open/closed accuracy [%]": ">= 98",
             "recall [%]": ">= 99", "false positives [%]": "<= 1", "ms/frame median": "<= 5"}
    for key in ours_result:
        print(f"| {key:32s} | {ours_result[key]:9.2f} | {rules_result[key]:9.2f} | {base_result[key]:9.2f} | "
              f"{goals.get(key, '')} |")
    print("(rules: ours without the learned models, palm_model and openness_model none; baseline has no "
          "orientation: n/a)")
    moving = _moving_hand_timing(HandDetector(KINECT_V1_DEPTH, cfg))
    for name, (ms, tracked) in moving.items():
        print(f"moving hand, {name}: {ms:.2f} ms/frame median ({tracked} of 150 frames found by tracking)")


if __name__ == "__main__":
    main()
