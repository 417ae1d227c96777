"""Calibrate the detector's palm offsets and open/closed threshold on synthetic scenes (never the benchmark's seed).

    python3 bench/calibrate_detector.py [--seeds 7 8] [--frames 500]

For every frame where the detector finds the hand it measures how far the true palm centre lies behind the mean
visible point of the detected palm disc along the viewing ray, and the hand's reach; it prints the median offset
of open hands, the least-squares offset of fists with its fist_front_weight (see palm_centre in hand_detector.py)
and the reach threshold that best separates open from closed, as YAML lines for config/detector.yaml. It also
fits the palm choice weights (palm_choice_*): on the nearest candidate silhouette that has a palm hypothesis
from which the detector's full-resolution refinement ends within GOOD_PALM of the true palm (laterally), a
conditional logit makes those good hypotheses win. The benchmark
(bench_detector.py) uses seed 2026, which this tool refuses."""
import argparse
import itertools
import os

import cv2
import numpy as np
from scipy.optimize import minimize

from jaco_hand_teleop.camera.hand_scene import random_scene
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH
from jaco_hand_teleop.camera.renderer import render_scene
from jaco_hand_teleop.config_loading import load_config, load_yaml_section
from jaco_hand_teleop.detection.candidate_segmentation import find_candidates
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.hand_parts import extract_hand_parts
from jaco_hand_teleop.detection.hand_detector import MAX_REFINED, HandDetector, detector_depth_image
from jaco_hand_teleop.detection.palm_choice import choice_weights
from jaco_hand_teleop.detection.palm_chooser import recentred

CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "config", "detector.yaml")
BENCH_SEED = 2026
WRONG_OBJECT = 0.06  # [m] detections farther than this from the truth are not the hand: left out
GOOD_PALM = 0.02     # [m] palm hypotheses laterally nearer than this to the true palm centre are right
RIDGE = 0.01         # L2 penalty of the palm choice fit (weights in the units of choice_weights)


def palm_choice_group(depth_mm: np.ndarray, truth, detector: HandDetector):
    """(cues N x 3, good N bools) of the nearest candidate with a palm hypothesis whose full-resolution palm
    centre (the detector's refinement started there) lies within GOOD_PALM of the true palm, laterally; or None."""
    cam, cfg = detector.intrinsics, detector.cfg
    image = detector_depth_image(depth_mm, cam, cfg)
    u, v = cam.project(truth.position)
    for candidate in itertools.islice(find_candidates(image, cam.fx, cam.fy, cfg), MAX_REFINED):
        h = candidate.hypotheses
        lateral = np.full(h.rows.size, np.inf)
        for i in range(h.rows.size):
            parts = extract_hand_parts(image, recentred(candidate, i), detector.focal, cfg)
            if parts is not None:
                pu, pv = parts.image_pixels(parts.centre[0], parts.centre[1])
                lateral[i] = np.hypot(pu - u, pv - v) * truth.position[2] / cam.fx
        if (lateral < GOOD_PALM).any():
            return h.cues, lateral < GOOD_PALM
    return None


def fit_palm_choice(groups) -> np.ndarray:
    """Weights (as choice_weights) maximising the softmax probability of the good hypotheses in each group."""
    def loss(w):
        total, grad = RIDGE * w @ w, 2 * RIDGE * w
        for cues, good in groups:
            score = cues @ w
            p = np.exp(score - score.max())
            p /= p.sum()
            p_good = p[good].sum()
            total -= np.log(p_good)
            grad -= (np.where(good, p, 0) / p_good - p) @ cues
        return total, grad
    return minimize(loss, np.zeros(3), jac=True, method="L-BFGS-B").x


def choice_accuracy(groups, weights: np.ndarray) -> float:
    """Share of groups whose best scored hypothesis is a good one."""
    return float(np.mean([good[np.argmax(cues @ weights)] for cues, good in groups]))


def measure(seeds, frames: int, cfg: DetectorConfig):
    """Per detected hand: (is_open truth, offset along the viewing ray [m], reach [m]); palm choice groups."""
    detector = HandDetector(KINECT_V1_DEPTH, cfg)
    rows, groups = [], []
    for seed in seeds:
        rng = np.random.default_rng(seed)
        for _ in range(frames):
            frame = render_scene(random_scene(rng), KINECT_V1_DEPTH, rng, with_rgb=False)
            if frame.truth.present:
                group = palm_choice_group(frame.depth_mm, frame.truth, detector)
                if group is not None:
                    groups.append(group)
            detector.reset()
            det = detector.detect(frame.depth_mm, 0.0)
            truth = frame.truth
            if not (truth.present and det.observation.present):
                continue
            if np.linalg.norm(det.observation.position - truth.position) > WRONG_OBJECT:
                continue
            centroid = det.pose.disc_centroid
            offset = float((truth.position - centroid) @ centroid) / float(np.linalg.norm(centroid))
            rows.append((truth.is_open, offset, det.openness.reach, det.pose.front_gap, det.openness.cut,
                         det.pose.plane_rms, det.openness.finger_area))
    return np.array(rows, float), groups


def best_threshold(feature: np.ndarray, is_open: np.ndarray) -> float:
    """Value of ``feature`` that classifies the most samples correctly (open above it): the middle of the
    range of such values, the farthest from both classes."""
    candidates = np.sort(feature)
    accuracy = np.array([np.mean((feature > t) == is_open) for t in candidates])
    best = np.nonzero(accuracy == accuracy.max())[0]
    low = candidates[best[0]]
    high = candidates[min(best[-1] + 1, candidates.size - 1)]  # the next value is still on the open side
    return float(0.5 * (low + high))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[7, 8])
    parser.add_argument("--frames", type=int, default=500)
    args = parser.parse_args()
    if BENCH_SEED in args.seeds:
        parser.error(f"seed {BENCH_SEED} is the benchmark's: calibrate on other seeds")
    cv2.setNumThreads(1)
    cfg = load_config(DetectorConfig, load_yaml_section(CONFIG, "hand_detector"), section="hand_detector")
    rows, groups = measure(args.seeds, args.frames, cfg)
    is_open = rows[:, 0] > 0.5
    print(f"{len(rows)} hands found within {1000 * WRONG_OBJECT:.0f} mm ({np.count_nonzero(is_open)} open)")
    print(f"  palm_offset_open: {np.median(rows[is_open, 1]):.4f}")
    fists = rows[~is_open]
    (offset, weight), *_ = np.linalg.lstsq(np.column_stack((np.ones(len(fists)), -fists[:, 3])), fists[:, 1],
                                           rcond=None)
    print(f"  palm_offset_closed: {offset:.4f}\n  fist_front_weight: {weight:.3f}")
    threshold = best_threshold(rows[:, 2], is_open)
    accuracy = np.mean((rows[:, 2] > threshold) == is_open)
    print(f"  open_reach: {threshold:.4f}   # {100 * accuracy:.1f} % of these hands classified right")
    reaching = rows[:, 2] > threshold
    fingers = best_threshold(rows[reaching, 6], is_open[reaching])
    accuracy = np.mean((rows[reaching, 6] > fingers) == is_open[reaching])
    print(f"  open_finger_area: {fingers:.2f}   # {100 * accuracy:.1f} % of the {np.count_nonzero(reaching)} hands"
          f" reaching farther")
    cut = rows[:, 4] > 0.5  # decided by the palm's flatness: at the border and not clearly open
    if cut.any():
        flat = best_threshold(-rows[cut, 5], is_open[cut])
        accuracy = np.mean((rows[cut, 5] < -flat) == is_open[cut])
        print(f"  open_plane_rms: {-flat:.4f}   # {100 * accuracy:.1f} % of the {np.count_nonzero(cut)} hands at the"
              f" border that are not clearly open")
    weights = fit_palm_choice(groups)
    print(f"palm choice on {len(groups)} silhouettes with a good hypothesis: {100 * choice_accuracy(groups, choice_weights(cfg)):.1f} %"
          f" right with the configured weights, {100 * choice_accuracy(groups, weights):.1f} % with these:")
    for name, value in zip(("prior", "depth", "height"), weights * (1, -1, -1)):
        print(f"  palm_choice_{name}: {value:.2f}")


if __name__ == "__main__":
    main()
