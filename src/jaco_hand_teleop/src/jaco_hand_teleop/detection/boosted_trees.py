"""A boosted ensemble of binary decision trees evaluated with numpy: a logistic probability from feature rows.

The models the detector ships (``models/*.npz``) are fitted by bench/train_detector_models.py; this module only
stores and evaluates them, so the detector needs no learning library at run time."""
from dataclasses import dataclass, field
from typing import Sequence, Tuple

import numpy as np

from jaco_hand_teleop.errors import TeleopError

ARRAYS = ("feature", "threshold", "left", "right", "value", "is_leaf", "roots", "baseline", "feature_names")


class ModelFileError(TeleopError, ValueError):
    """A model file is missing, unreadable, or made for other features; the message says which and what is
    expected."""


@dataclass(frozen=True)
class BoostedTrees:
    """Trees stored node by node (all trees in one set of arrays): a row goes to ``left`` when its ``feature``
    value is <= ``threshold``, else ``right``, until a leaf; the decision is ``baseline`` plus the leaves'
    ``value``s, and the probability its logistic function."""

    feature: np.ndarray    # int, per node
    threshold: np.ndarray  # float, per node
    left: np.ndarray       # int, per node: index of the left child (leaves: themselves)
    right: np.ndarray      # int, per node
    value: np.ndarray      # float, per node: the leaf's share of the decision (0 for inner nodes)
    is_leaf: np.ndarray    # bool, per node
    roots: np.ndarray      # int, per tree: index of its root node
    baseline: float        # decision before any tree
    feature_names: Tuple[str, ...]  # what each feature column is (checked against the code's features)
    depth: int = field(init=False)  # decisions on the longest root-to-leaf path
    children: np.ndarray = field(init=False, repr=False)  # int, per node: (left, right)

    def __post_init__(self):
        itself = np.arange(self.is_leaf.size)  # leaves become their own children: evaluation stays there
        object.__setattr__(self, "left", np.where(self.is_leaf, itself, self.left).astype(np.intp))
        object.__setattr__(self, "right", np.where(self.is_leaf, itself, self.right).astype(np.intp))
        object.__setattr__(self, "depth", tree_depth(self.left, self.right, self.is_leaf, self.roots))
        object.__setattr__(self, "children", np.stack([self.left, self.right], axis=1))

    def decision(self, features: np.ndarray) -> np.ndarray:
        """Decision values (N,) of the feature rows ``features`` (N x len(feature_names))."""
        features = np.asarray(features, dtype=np.float64)
        nodes = np.broadcast_to(self.roots, (features.shape[0], self.roots.size))
        rows = np.arange(features.shape[0])[:, None]
        for _ in range(self.depth):
            nodes = self.children[nodes, (features[rows, self.feature[nodes]] > self.threshold[nodes]).view(np.int8)]
        return self.baseline + self.value[nodes].sum(axis=1)

    def probability(self, features: np.ndarray) -> np.ndarray:
        """[0..1] (N,): the logistic function of :meth:`decision`."""
        return 1.0 / (1.0 + np.exp(-self.decision(features)))

    def save(self, path: str) -> None:
        """Write the model to the ``.npz`` file ``path``."""
        np.savez(path, feature=self.feature, threshold=self.threshold, left=self.left, right=self.right,
                 value=self.value, is_leaf=self.is_leaf, roots=self.roots, baseline=np.array(self.baseline),
                 feature_names=np.array(self.feature_names))


def tree_depth(left: np.ndarray, right: np.ndarray, is_leaf: np.ndarray, roots: np.ndarray) -> int:
    """Decisions on the longest root-to-leaf path of the trees; raises ModelFileError on a cycle."""
    level, frontier = 0, np.asarray(roots)
    while True:
        frontier = frontier[~is_leaf[frontier]]
        if frontier.size == 0:
            return level
        level += 1
        if level > is_leaf.size:
            raise ModelFileError("the trees' links form a cycle")
        frontier = np.concatenate([left[frontier], right[frontier]])


def load_boosted_trees(path: str, feature_names: Sequence[str]) -> BoostedTrees:
    """The model in the ``.npz`` file ``path``, checked to take exactly ``feature_names`` (in that order).

    Raises ModelFileError when the file is missing or unreadable, lacks one of ARRAYS, or was made for other
    features (retrain with bench/train_detector_models.py)."""
    try:
        with np.load(path, allow_pickle=False) as data:
            arrays = {name: data[name] for name in ARRAYS}
    except FileNotFoundError:
        raise ModelFileError(f"model file {path!r} does not exist") from None
    except KeyError as exc:
        raise ModelFileError(f"model file {path!r} lacks {exc.args[0]}: a model holds the arrays "
                             f"{', '.join(ARRAYS)}") from None
    except (OSError, ValueError) as exc:
        raise ModelFileError(f"model file {path!r} cannot be read as a .npz model: {exc}") from None
    names = tuple(str(name) for name in arrays["feature_names"])
    if names != tuple(feature_names):
        raise ModelFileError(f"model file {path!r} was made for the features {', '.join(names)}; the detector "
                             f"computes {', '.join(feature_names)} (retrain with bench/train_detector_models.py)")
    nodes = arrays["feature"].size
    if any(arrays[name].shape != (nodes,) for name in ("threshold", "left", "right", "value", "is_leaf")) \
            or arrays["roots"].size == 0 or nodes == 0:
        raise ModelFileError(f"model file {path!r} has per-node arrays of different lengths or no trees")
    inner = ~arrays["is_leaf"].astype(bool)
    links = np.concatenate([arrays["left"][inner], arrays["right"][inner], arrays["roots"]])
    if (links < 0).any() or (links >= nodes).any() or (arrays["feature"][inner] < 0).any() \
            or (arrays["feature"][inner] >= len(names)).any():
        raise ModelFileError(f"model file {path!r} refers to nodes or features that do not exist")
    try:
        return BoostedTrees(feature=np.where(inner, arrays["feature"], 0).astype(np.intp),
                            threshold=arrays["threshold"].astype(np.float64), left=arrays["left"],
                            right=arrays["right"], value=arrays["value"].astype(np.float64), is_leaf=~inner,
                            roots=arrays["roots"].astype(np.intp), baseline=float(arrays["baseline"]),
                            feature_names=names)
    except ModelFileError as exc:
        raise ModelFileError(f"model file {path!r}: {exc}") from None
