"""Fit the detector's two learned models on synthetic scenes and compare them with the rules on held-out seeds.

    python3 bench/train_detector_models.py [--seeds 7,8,100-134] [--held-out 9-12] [--frames 500] [--jobs N]
                                           [--out DIR]

1. Palm chooser (palm_model): every palm hypothesis (width maximum) of the first MAX_REFINED candidates of each
   frame, with palm_chooser.FEATURE_NAMES, labelled "palm" when it lies within PALM_RADIUS of the true palm
   centre (laterally, at the true depth).
2. Openness model (openness_model): every frame where the detector, with the new palm chooser and the open/closed
   rule, finds the hand, with openness_model.FEATURE_NAMES, labelled with the true open/closed state.

Both are scikit-learn histogram gradient boosting classifiers (python3-sklearn; only this tool needs it), saved
as boosted_trees.BoostedTrees .npz files (default: the detector's built-in models). The last part prints the
held-out seeds' palm error, open/closed accuracy, recall and false positives with the rules alone, with the palm
chooser, and with both. The benchmark's seed (bench_detector.py: 2026) is refused for training."""
import argparse
import multiprocessing
import os
import sys
import time
from dataclasses import replace
from typing import List

import numpy as np

from jaco_hand_teleop.camera.hand_scene import random_scene
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH
from jaco_hand_teleop.camera.renderer import render_scene
from jaco_hand_teleop.config_loading import load_config, load_yaml_section
from jaco_hand_teleop.detection import openness_model, palm_chooser
from jaco_hand_teleop.detection.boosted_trees import BoostedTrees
from jaco_hand_teleop.detection.candidate_segmentation import find_candidates
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.detector_models import BUILTIN_FILES, MODEL_DIR
from jaco_hand_teleop.detection.hand_detector import MAX_REFINED, HandDetector, detector_depth_image

CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "config", "detector.yaml")
BENCH_SEED = 2026
PALM_RADIUS = 0.02  # [m] hypotheses laterally nearer than this to the true palm centre are the palm
FITS = {  # histogram gradient boosting settings of each model
    "palm_model": dict(max_iter=300, learning_rate=0.1, max_depth=5, max_leaf_nodes=15, min_samples_leaf=20,
                       l2_regularization=1.0, random_state=0),
    "openness_model": dict(max_iter=300, learning_rate=0.05, max_depth=5, max_leaf_nodes=15, min_samples_leaf=20,
                           l2_regularization=1.0, random_state=0),
}
CAM = KINECT_V1_DEPTH


def seed_list(text: str) -> List[int]:
    """"7,8,100-134" -> [7, 8, 100, ..., 134]."""
    seeds = []
    for part in text.split(","):
        low, _, high = part.partition("-")
        seeds.extend(range(int(low), int(high or low) + 1))
    return seeds


def base_config() -> DetectorConfig:
    return load_config(DetectorConfig, load_yaml_section(CONFIG, "hand_detector"), section="hand_detector")


def _frames(seed: int, count: int):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        frame = render_scene(random_scene(rng), CAM, rng, with_rgb=False)
        yield frame.depth_mm, frame.truth


def chooser_rows(job):
    """(features, labels) of every palm hypothesis of the seed's frames."""
    seed, count, cfg = job
    focal = float(np.sqrt(CAM.fx * CAM.fy))
    features, labels = [], []
    for depth_mm, truth in _frames(seed, count):
        image = detector_depth_image(depth_mm, CAM, cfg)
        if truth.present:
            u, v = CAM.project(truth.position)
        for index, candidate in enumerate(find_candidates(image, CAM.fx, CAM.fy, cfg)):
            if index == MAX_REFINED:
                break
            features.append(palm_chooser.hypothesis_features(image, candidate, index, focal, cfg))
            hyp = candidate.hypotheses
            if truth.present:
                lateral = np.hypot(hyp.cols * image.step - u, hyp.rows * image.step - v) * truth.position[2] / focal
                labels.append(lateral < PALM_RADIUS)
            else:
                labels.append(np.zeros(hyp.rows.size, bool))
    width = len(palm_chooser.FEATURE_NAMES)
    return (np.vstack(features) if features else np.empty((0, width))), np.concatenate(labels or [[]]).astype(bool)


def openness_rows(job):
    """(features, labels) of every frame of the seed where the detector (rule openness) finds the hand."""
    seed, count, cfg = job
    detector = HandDetector(CAM, cfg)
    features, labels = [], []
    for depth_mm, truth in _frames(seed, count):
        detector.reset()
        found = detector.detect(depth_mm, 0.0)
        if not (truth.present and found.observation.present):
            continue
        image = detector_depth_image(depth_mm, CAM, cfg)
        features.append(openness_model.openness_features(image, found.openness, found.pose,
                                                         found.parts.palm_radius_m(detector.focal), detector.focal,
                                                         found.parts.arm_direction))
        labels.append(truth.is_open)
    return np.array(features).reshape(-1, len(openness_model.FEATURE_NAMES)), np.array(labels, bool)


def evaluation(job):
    """Palm errors [mm], open/closed right, misses and false positives, hand frames and empty frames."""
    seed, count, cfg = job
    detector = HandDetector(CAM, cfg)
    errors, right, misses, false_pos, empty = [], [], 0, 0, 0
    for depth_mm, truth in _frames(seed, count):
        detector.reset()
        obs = detector.detect(depth_mm, 0.0).observation
        empty += not truth.present
        if truth.present and obs.present:
            errors.append(1000.0 * np.linalg.norm(obs.position - truth.position))
            right.append(obs.is_open == truth.is_open)
        misses += truth.present and not obs.present
        false_pos += obs.present and not truth.present
    return errors, right, misses, false_pos, empty


def boosted_trees(model, feature_names) -> BoostedTrees:
    """A fitted sklearn HistGradientBoostingClassifier (binary) as :class:`BoostedTrees`."""
    fields = {name: [] for name in ("feature", "threshold", "left", "right", "value", "is_leaf")}
    roots, offset = [], 0
    for (predictor,) in model._predictors:
        nodes = predictor.nodes
        roots.append(offset)
        leaf = nodes["is_leaf"].astype(bool)
        fields["feature"].append(nodes["feature_idx"].astype(np.int64))
        fields["threshold"].append(nodes["num_threshold"].astype(np.float64))
        fields["left"].append(nodes["left"].astype(np.int64) + offset)  # leaves: BoostedTrees links them to
        fields["right"].append(nodes["right"].astype(np.int64) + offset)  # themselves
        fields["value"].append(np.where(leaf, nodes["value"], 0.0).astype(np.float64))
        fields["is_leaf"].append(leaf)
        offset += len(nodes)
    return BoostedTrees(**{name: np.concatenate(parts) for name, parts in fields.items()},
                        roots=np.array(roots, np.int64), baseline=float(np.ravel(model._baseline_prediction)[0]),
                        feature_names=tuple(feature_names))


def fit(key: str, features: np.ndarray, labels: np.ndarray, path: str, feature_names) -> None:
    from sklearn.ensemble import HistGradientBoostingClassifier  # only this tool needs scikit-learn
    start = time.perf_counter()
    model = HistGradientBoostingClassifier(**FITS[key]).fit(features, labels)
    trees = boosted_trees(model, feature_names)
    check = features[:2000]
    gap = np.abs(trees.decision(check) - model.decision_function(check)).max()
    if gap > 1e-6:
        raise RuntimeError(f"{key}: the exported trees differ from scikit-learn's by {gap} on training rows")
    trees.save(path)
    print(f"{key}: {labels.size} rows, {100 * labels.mean():.1f} % positive, {len(model._predictors)} trees, "
          f"fitted in {time.perf_counter() - start:.0f} s -> {path}")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", default="7,8,100-134", help="training seeds (default 7,8,100-134)")
    parser.add_argument("--held-out", default="9-12", help="evaluation seeds, never trained on (default 9-12)")
    parser.add_argument("--frames", type=int, default=500, help="frames per seed (default 500)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count(), help="processes (default: one per core)")
    parser.add_argument("--out", default=MODEL_DIR, help=f"directory of the model files (default {MODEL_DIR})")
    args = parser.parse_args()
    seeds, held_out = seed_list(args.seeds), seed_list(args.held_out)
    if BENCH_SEED in seeds + held_out:
        print(f"train_detector_models: seed {BENCH_SEED} is the benchmark's; it is never used here", file=sys.stderr)
        return 2
    if set(seeds) & set(held_out):
        print(f"train_detector_models: seeds {sorted(set(seeds) & set(held_out))} are both trained on and held out",
              file=sys.stderr)
        return 2
    try:
        import sklearn  # noqa: F401
    except ImportError:
        print("train_detector_models: needs scikit-learn (apt-get install python3-sklearn)", file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    paths = {key: os.path.join(args.out, name) for key, name in BUILTIN_FILES.items()}
    rules = replace(base_config(), palm_model="none", openness_model="none")
    with multiprocessing.get_context("fork").Pool(args.jobs) as pool:
        jobs = [(seed, args.frames, rules) for seed in seeds]
        parts = pool.map(chooser_rows, jobs)
        fit("palm_model", np.vstack([p[0] for p in parts]), np.concatenate([p[1] for p in parts]),
            paths["palm_model"], palm_chooser.FEATURE_NAMES)
        chooser = replace(rules, palm_model=paths["palm_model"])
        parts = pool.map(openness_rows, [(seed, args.frames, chooser) for seed in seeds])
        fit("openness_model", np.vstack([p[0] for p in parts]), np.concatenate([p[1] for p in parts]),
            paths["openness_model"], openness_model.FEATURE_NAMES)
        both = replace(chooser, openness_model=paths["openness_model"])
        print(f"\nheld-out seeds {args.held_out}, {args.frames} frames each\n")
        print("| detector | palm error median [mm] | p90 [mm] | open/closed [%] | recall [%] | false positives [%] |")
        print("|---|---|---|---|---|---|")
        for name, cfg in (("rules", rules), ("palm chooser", chooser), ("palm chooser + openness model", both)):
            results = pool.map(evaluation, [(seed, args.frames, cfg) for seed in held_out])
            errors = np.concatenate([r[0] for r in results])
            right = np.concatenate([r[1] for r in results])
            misses, false_pos, empty = (sum(r[k] for r in results) for k in (2, 3, 4))
            print(f"| {name} | {np.median(errors):.2f} | {np.percentile(errors, 90):.2f} | "
                  f"{100 * right.mean():.2f} | {100 * errors.size / (errors.size + misses):.2f} | "
                  f"{100 * false_pos / max(1, empty):.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
