"""Hand detector benchmark: ours vs ours without its learned models (the rules alone) and the plain baseline
(nearest blob + distance transform + convexity defects), on fixed synthetic sets, in the same run, on one core.

    python3 bench/bench_detector.py [--frames 1000] [--seed 2026] [--cell-frames 120]

Part 1, the reference set (as before): random_scene (distance 0.5-1.2 m, palm tilt up to +/-40 deg about each
axis, open and closed, forearm down/back or up to 45 deg towards the camera, torso 0.05-0.6 m behind the palm,
10 % of palms within 25 px of the border, 10 % hand-absent scenes), Kinect v1 at 640x480.
Part 2, per situation and camera model (--cell-frames each): the camera rolled by quarter turns so that the arm
enters from below, the left, the top or the right (camera/rolled_view.py), the hand pointing at the camera
(forearm 60-85 deg back from straight down), through the Kinect v1 model, a RealSense D435-like active-stereo
model at 848x480 and the sparse SR305-like one (~20 % of the in-range pixels read, camera/stereo_noise.py),
and at 320x240 (Kinect model) and 1280x720 (D435 model) with the arm from any side.
The detector's calibration used seeds 7 and 8 (bench/calibrate_detector.py) and its learned models seeds 7, 8
and 100-134 (bench/train_detector_models.py); the sets here are drawn from (--seed, cell) seed sequences, never
those. Each frame is detected on its own (tracking off); a last part times a smoothly moving hand with tracking
against the same frames with full searches. ms/frame is the CPU time of the detecting thread (time.thread_time:
the cost on one core, which other processes sharing the core do not inflate); the wall-clock median is printed
beside it."""
import argparse
import os
import time
from dataclasses import replace

import cv2
import numpy as np
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.camera.hand_scene import HandPose, Scene, random_scene
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH, CameraIntrinsics
from jaco_hand_teleop.camera.kinect_noise import KinectNoise
from jaco_hand_teleop.camera.renderer import render_scene
from jaco_hand_teleop.camera.rolled_view import render_rolled, upright_intrinsics
from jaco_hand_teleop.camera.stereo_noise import SPARSE_SR305, ActiveStereoNoise
from jaco_hand_teleop.config_loading import load_config, load_yaml_section
from jaco_hand_teleop.detection.baseline_detector import BaselineDetector
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.hand_detector import HandDetector

CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "config", "detector.yaml")
D435_848 = CameraIntrinsics(width=848, height=480, fx=426.0, fy=426.0, cx=423.5, cy=239.5)   # 87 deg wide
D435_1280 = CameraIntrinsics(width=1280, height=720, fx=640.0, fy=640.0, cx=639.5, cy=359.5)
SR305 = CameraIntrinsics(width=640, height=480, fx=475.0, fy=475.0, cx=319.5, cy=239.5)     # 68 deg wide
KINECT_320 = CameraIntrinsics(width=320, height=240, fx=290.0, fy=290.0, cx=159.5, cy=119.5)
CAMERAS = {"kinect v1 640x480": (KINECT_V1_DEPTH, KinectNoise()),
           "d435 848x480": (D435_848, ActiveStereoNoise()),
           "sr305 sparse 640x480": (SR305, SPARSE_SR305)}
SITUATIONS = {"arm from below": (0, {}), "arm from the left": (1, {}), "arm from the top": (2, {}),
              "arm from the right": (3, {}),
              "pointing at the camera": (0, {"forearm_toward_camera_deg": -60.0, "forearm_away_deg": 85.0})}
RESOLUTIONS = {"kinect v1 320x240, any side": (KINECT_320, KinectNoise()),
               "d435 1280x720, any side": (D435_1280, ActiveStereoNoise())}


def _frames(count: int, seed: int):
    rng = np.random.default_rng(seed)
    return [render_scene(random_scene(rng), KINECT_V1_DEPTH, rng, with_rgb=False) for _ in range(count)]


def _cell_frames(count: int, seed, intrinsics: CameraIntrinsics, sensor, quarter_turns, scene_args):
    """``count`` frames of random scenes through the camera ``intrinsics`` and ``sensor``, rolled by
    ``quarter_turns`` (an int, or None: each frame another side)."""
    rng = np.random.default_rng(seed)
    frames = []
    for i in range(count):
        turns = quarter_turns if quarter_turns is not None else i % 4
        upright = upright_intrinsics(intrinsics, turns)
        scene = random_scene(rng, intrinsics=upright, **scene_args)
        frames.append(render_rolled(scene, intrinsics, turns, rng, sensor))
    return frames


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
    errors = errors or [float("nan")]
    return {"palm error median [mm]": np.median(errors), "palm error p90 [mm]": np.percentile(errors, 90),
            "orientation error median [deg]": np.median(angles) if angles else float("nan"),
            "open/closed accuracy [%]": 100.0 * np.mean(correct_open) if correct_open else float("nan"),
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


def _per_situation(args, cfg: DetectorConfig, rules_cfg: DetectorConfig) -> None:
    """Part 2: one row per situation, camera model and detector."""
    cells = [(f"{situation}, {camera}", CAMERAS[camera], turns, scene_args)
             for camera in CAMERAS for situation, (turns, scene_args) in SITUATIONS.items()]
    cells += [(name, model, None, {}) for name, model in RESOLUTIONS.items()]
    keys = ("palm error median [mm]", "palm error p90 [mm]", "open/closed accuracy [%]", "recall [%]",
            "false positives [%]", "ms/frame median", "ms/frame p99")
    print(f"\nper situation and camera model ({args.cell_frames} frames each, seed ({args.seed}, cell); "
          f"goals: median <= 10 mm, p90 <= 25 mm, open/closed >= 98 %, recall >= 99 %, false positives <= 1 %, "
          f"<= 5 ms at 640x480)\n")
    print("| situation, camera | detector | hands / none | median mm | p90 mm | open % | recall % | FP % | "
          "ms median | ms p99 |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    total = 0
    for index, (name, (intrinsics, sensor), turns, scene_args) in enumerate(cells):
        frames = _cell_frames(args.cell_frames, (args.seed, index), intrinsics, sensor, turns, scene_args)
        total += len(frames)
        detectors = (("ours", _single_frames(HandDetector(intrinsics, cfg))),
                     ("rules", _single_frames(HandDetector(intrinsics, rules_cfg))),
                     ("baseline", BaselineDetector(intrinsics, cfg).detect))
        for label, detect in detectors:
            result, (with_hand, without) = _score(frames, detect)
            values = " | ".join(f"{result[k]:.1f}" if np.isfinite(result[k]) else "n/a" for k in keys)
            print(f"| {name} | {label} | {with_hand} / {without} | {values} |", flush=True)
    print(f"({total} frames in part 2)")


def _single_frames(detector: HandDetector):
    """A detect function that forgets the track before each frame (every frame a full search)."""
    def detect(depth, stamp):
        detector.reset()
        return detector.detect(depth, stamp).observation
    return detect


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--frames", type=int, default=1000, help="frames of the reference set")
    parser.add_argument("--seed", type=int, default=2026)
    parser.add_argument("--cell-frames", type=int, default=120, help="frames per situation and camera model")
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    cv2.setNumThreads(1)
    cfg = load_config(DetectorConfig, load_yaml_section(CONFIG, "hand_detector"), section="hand_detector")
    print(f"rendering {args.frames} frames (seed {args.seed}) ...", flush=True)
    frames = _frames(args.frames, args.seed)

    ours_result, (with_hand, without) = _score(frames, _single_frames(HandDetector(KINECT_V1_DEPTH, cfg)))
    rules_cfg = replace(cfg, palm_model="none", openness_model="none")
    rules_result, _ = _score(frames, _single_frames(HandDetector(KINECT_V1_DEPTH, rules_cfg)))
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
    _per_situation(args, cfg, rules_cfg)
    moving = _moving_hand_timing(HandDetector(KINECT_V1_DEPTH, cfg))
    for name, (ms, tracked) in moving.items():
        print(f"moving hand, {name}: {ms:.2f} ms/frame median ({tracked} of 150 frames found by tracking)")


if __name__ == "__main__":
    main()
