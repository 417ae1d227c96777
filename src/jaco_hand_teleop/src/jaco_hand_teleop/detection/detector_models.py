"""The detector's learned models, chosen by the ``palm_model`` and ``openness_model`` parameters: ``builtin``
(the files shipped in ``models/``), ``none`` (the hand-written rules only) or the path of a ``.npz`` model."""
import functools
import os
from dataclasses import dataclass
from typing import Optional

from jaco_hand_teleop.detection import openness_model, palm_chooser
from jaco_hand_teleop.detection.boosted_trees import ModelFileError, load_boosted_trees
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.openness_model import OpennessModel
from jaco_hand_teleop.detection.palm_chooser import PalmChooser

MODEL_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "models")
BUILTIN_FILES = {"palm_model": "palm_chooser.npz", "openness_model": "openness.npz"}
FEATURES = {"palm_model": palm_chooser.FEATURE_NAMES, "openness_model": openness_model.FEATURE_NAMES}


@dataclass(frozen=True)
class DetectorModels:
    """The loaded models; None where the rules decide alone."""

    palm_chooser: Optional[PalmChooser] = None
    openness: Optional[OpennessModel] = None


def model_path(key: str, value: str) -> Optional[str]:
    """The file the parameter ``key`` = ``value`` names (None for ``none``)."""
    if value == "none":
        return None
    if value == "builtin":
        return os.path.join(MODEL_DIR, BUILTIN_FILES[key])
    return os.path.expanduser(value)


@functools.lru_cache(maxsize=8)
def _load(palm: str, openness: str) -> DetectorModels:
    loaded = {}
    for key, value in (("palm_model", palm), ("openness_model", openness)):
        path = model_path(key, value)
        try:
            loaded[key] = None if path is None else load_boosted_trees(path, FEATURES[key])
        except ModelFileError as exc:
            raise ModelFileError(f"{key}: {exc} ({key} is builtin, none or the path of a .npz model)") from None
    return DetectorModels(
        palm_chooser=None if loaded["palm_model"] is None else PalmChooser(loaded["palm_model"]),
        openness=None if loaded["openness_model"] is None else OpennessModel(loaded["openness_model"]))


def load_detector_models(cfg: DetectorConfig) -> DetectorModels:
    """The models ``cfg`` names (each file read once per process). Raises ModelFileError naming the parameter."""
    return _load(cfg.palm_model, cfg.openness_model)
