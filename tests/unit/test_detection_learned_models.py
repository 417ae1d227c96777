"""The detector's learned parts: the boosted-tree evaluator against hand-computed trees and scikit-learn, the
depth context's metric rings, model loading and its errors, and the shipped models on situations the rules
alone get wrong."""
import os
import sys

import numpy as np
import pytest

from jaco_hand_teleop.camera.hand_scene import HandPose, Scene
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH
from jaco_hand_teleop.camera.renderer import render_scene
from jaco_hand_teleop.detection import depth_context
from jaco_hand_teleop.detection.boosted_trees import BoostedTrees, ModelFileError, load_boosted_trees
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.detector_models import BUILTIN_FILES, MODEL_DIR, load_detector_models
from jaco_hand_teleop.detection.hand_detector import HandDetector

BENCH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench")
CAM = KINECT_V1_DEPTH


def _two_trees() -> BoostedTrees:
    """Tree A: x0 <= 0.5 -> -1.0 else +2.0. Tree B: x1 <= 3 -> (x0 <= -1 -> 0.5 else 0.25) else -0.75."""
    #                 A0   A1    A2   B3   B4    B5    B6   B7
    return BoostedTrees(
        feature=np.array([0, 0, 0, 1, 0, 0, 0, 0]), threshold=np.array([0.5, 0, 0, 3.0, -1.0, 0, 0, 0]),
        left=np.array([1, 1, 2, 4, 6, 5, 6, 7]), right=np.array([2, 1, 2, 5, 7, 5, 6, 7]),
        value=np.array([0, -1.0, 2.0, 0, 0, -0.75, 0.5, 0.25]),
        is_leaf=np.array([False, True, True, False, False, True, True, True]), roots=np.array([0, 3]),
        baseline=0.1, feature_names=("x0", "x1"))


def test_boosted_trees_follow_each_tree_to_its_leaf():
    rows = np.array([[0.0, 0.0], [1.0, 0.0], [-2.0, 5.0], [0.5, 3.0], [-1.0, 2.0]])
    expected = 0.1 + np.array([-1.0 + 0.25, 2.0 + 0.25, -1.0 - 0.75, -1.0 + 0.25, -1.0 + 0.5])
    trees = _two_trees()
    assert np.allclose(trees.decision(rows), expected)
    assert np.allclose(trees.probability(rows), 1.0 / (1.0 + np.exp(-expected)))


def test_boosted_trees_survive_a_save_and_load(tmp_path):
    path = str(tmp_path / "model.npz")
    _two_trees().save(path)
    rows = np.random.default_rng(0).normal(0, 3, (50, 2))
    assert np.allclose(load_boosted_trees(path, ("x0", "x1")).decision(rows), _two_trees().decision(rows))


def test_model_files_for_other_features_or_broken_ones_are_refused_with_the_reason(tmp_path):
    path = str(tmp_path / "model.npz")
    _two_trees().save(path)
    with pytest.raises(ModelFileError, match="made for the features x0, x1; the detector computes a, b"):
        load_boosted_trees(path, ("a", "b"))
    with pytest.raises(ModelFileError, match="does not exist"):
        load_boosted_trees(str(tmp_path / "missing.npz"), ("x0", "x1"))
    broken = dict(np.load(path))
    broken["left"] = broken["left"] + 100
    np.savez(path, **broken)
    with pytest.raises(ModelFileError, match="nodes or features that do not exist"):
        load_boosted_trees(path, ("x0", "x1"))
    del broken["value"]
    np.savez(path, **broken)
    with pytest.raises(ModelFileError, match="lacks value"):
        load_boosted_trees(path, ("x0", "x1"))
    (tmp_path / "text.npz").write_text("not a model")
    with pytest.raises(ModelFileError, match="cannot be read"):
        load_boosted_trees(str(tmp_path / "text.npz"), ("x0", "x1"))


def test_exported_scikit_learn_model_decides_as_scikit_learn_does():
    from sklearn.ensemble import HistGradientBoostingClassifier
    sys.path.insert(0, BENCH)
    try:
        from train_detector_models import boosted_trees
    finally:
        sys.path.remove(BENCH)
    rng = np.random.default_rng(1)
    features = rng.normal(size=(600, 4))
    labels = features[:, 0] * features[:, 1] + np.sin(3 * features[:, 2]) > 0.2
    model = HistGradientBoostingClassifier(max_iter=40, max_leaf_nodes=7, random_state=0).fit(features, labels)
    trees = boosted_trees(model, ("a", "b", "c", "d"))
    fresh = rng.normal(size=(300, 4))
    assert np.allclose(trees.decision(fresh), model.decision_function(fresh), atol=1e-9)
    assert np.allclose(trees.probability(fresh), model.predict_proba(fresh)[:, 1], atol=1e-9)


def test_depth_context_rings_have_the_same_radii_in_metres_at_any_depth():
    """A disc of radius 0.06 m, 0.1 m in front of a wall: rings inside it read 0, outside it the wall."""
    for z in (0.7, 1.4):
        focal = 580.0
        rows, cols = np.mgrid[:480, :640]
        image = np.full((480, 640), z + 0.1, np.float32)
        image[(rows - 240) ** 2 + (cols - 320) ** 2 <= (0.06 * focal / z) ** 2] = z
        samples = depth_context.ring_samples(np.array([240]), np.array([320]), np.array([z]), focal, image.shape)
        values = depth_context.relative_depth(image, samples, np.array([z]))[0].reshape(
            len(depth_context.RING_RADII), depth_context.RING_DIRECTIONS)
        radii = np.asarray(depth_context.RING_RADII)
        assert np.allclose(values[radii < 0.06], 0.0, atol=1e-6)
        assert np.allclose(values[radii > 0.06], 0.1, atol=1e-6)


def test_depth_context_marks_holes_and_samples_off_the_image():
    image = np.zeros((120, 160), np.float32)
    image[:, :80] = 1.0
    samples = depth_context.ring_samples(np.array([10]), np.array([79]), np.array([1.0]), 145.0, image.shape)
    values = depth_context.relative_depth(image, samples, np.array([1.0]))[0]
    offsets = depth_context.RING_OFFSETS
    rows, cols = 10 + offsets[:, 0] * 145.0, 79 + offsets[:, 1] * 145.0
    off = (np.round(rows) < 0) | (np.round(rows) >= 120)
    assert off.any() and np.all(values[off] == depth_context.OFF_IMAGE)
    right = ~off & (np.round(cols) >= 80)
    assert right.any() and np.all(values[right] == depth_context.HOLE)
    assert len(depth_context.context_names("d")) == offsets.shape[0]


def test_shipped_models_load_and_none_turns_them_off():
    for name in BUILTIN_FILES.values():
        assert os.path.exists(os.path.join(MODEL_DIR, name))
    models = load_detector_models(DetectorConfig())
    assert models.palm_chooser is not None and models.openness is not None
    rules = load_detector_models(DetectorConfig(palm_model="none", openness_model="none"))
    assert rules.palm_chooser is None and rules.openness is None


def test_a_missing_model_file_names_the_parameter_and_the_choices(tmp_path):
    with pytest.raises(ModelFileError, match=r"palm_model: .*does not exist .*builtin, none or the path"):
        HandDetector(CAM, DetectorConfig(palm_model=str(tmp_path / "nothing.npz")))


# Held-out development scenes the rules get wrong (bench/train_detector_models.py never trains on seeds 9-12).
# Seed 9, frame 169: an open hand, fingers together, its forearm tilted 35 deg towards the camera so that the
# elbow is 0.18 m nearer than the palm and as wide: the rules put the palm on the forearm (145 mm off, "closed").
FOREARM_TOWARDS_CAMERA = Scene(
    hand=HandPose((-0.3026, 0.1484, 0.9648), (0.6841, -0.5801, -0.0248, 0.4415), 0.99),
    forearm_direction=(0.2580, 0.8513, -0.5248), torso_depth_offset=0.10, torso_lateral_offset=(0.268, 0.250))
# Seed 9, frame 196: a fist at 1.14 m, the torso 6 cm behind it, the forearm going down and back: the rules put
# the palm on the forearm (167-170 mm off) and mostly call the hand open.
FIST_BEFORE_THE_CHEST = Scene(
    hand=HandPose((0.1369, 0.0389, 1.1396), (0.7546, -0.5529, 0.0331, -0.3518), 0.03),
    forearm_direction=(0.1480, 0.9214, -0.3886), torso_depth_offset=0.06, torso_lateral_offset=(0.274, 0.246))
# Seed 9, frame 117: an open hand at 0.81 m, the forearm going down and away from the camera, the torso 9 cm
# behind: the rules put the palm centre 42-46 mm off, towards the wrist.
OPEN_HAND_FOREARM_AWAY = Scene(
    hand=HandPose((0.2259, 0.1048, 0.8099), (0.6586, -0.6879, 0.1704, -0.2530), 0.92),
    forearm_direction=(0.1266, 0.6410, 0.7676), torso_depth_offset=0.09, torso_lateral_offset=(0.250, 0.316))


@pytest.mark.parametrize("scene", [FOREARM_TOWARDS_CAMERA, FIST_BEFORE_THE_CHEST, OPEN_HAND_FOREARM_AWAY])
def test_the_learned_models_find_palms_and_open_or_closed_where_the_rules_do_not(scene):
    found = []
    for seed in range(3):
        frame = render_scene(scene, CAM, np.random.default_rng(seed), with_rgb=False)
        obs = HandDetector(CAM, DetectorConfig()).detect(frame.depth_mm, 0.0).observation
        found.append(obs.present and obs.is_open == frame.truth.is_open
                     and np.linalg.norm(obs.position - frame.truth.position) < 0.03)
    assert sum(found) >= 2
