"""The detector's YAML loads and is validated; the detect_hand tool prints JSON lines and exits 2 on bad input."""
import json
import os
import subprocess
import sys

import cv2
import numpy as np
import pytest

from jaco_hand_teleop.camera.hand_scene import HandPose, Scene
from jaco_hand_teleop.camera.renderer import render_scene
from jaco_hand_teleop.config_loading import load_config, load_yaml_section
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.errors import ConfigError

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")
YAML = os.path.join(ROOT, "config", "detector.yaml")
TOOL = os.path.join(ROOT, "src", "jaco_hand_teleop", "scripts", "detect_hand")


def test_the_yaml_sets_every_parameter_and_loads():
    values = load_yaml_section(YAML, "hand_detector")
    assert set(values) == {f for f in DetectorConfig.__dataclass_fields__}
    assert load_config(DetectorConfig, values, section="hand_detector") == DetectorConfig()


@pytest.mark.parametrize("values, key", [({"coarse_spacing": 0}, "coarse_spacing"), ({"arm_prior": "left"}, "arm_prior"),
                                         ({"min_range": 2.0, "max_range": 1.0}, "max_range"),
                                         ({"no_such_key": 1}, "no_such_key")])
def test_bad_values_name_the_key(values, key):
    with pytest.raises(ConfigError, match=key):
        load_config(DetectorConfig, values, section="hand_detector")


def test_detect_hand_prints_one_json_line_per_image(tmp_path):
    frame = render_scene(Scene(hand=HandPose((0.05, 0.02, 0.8), openness=0.0)), rng=np.random.default_rng(2),
                         with_rgb=False)
    hand, empty = str(tmp_path / "hand.png"), str(tmp_path / "empty.png")
    cv2.imwrite(hand, frame.depth_mm)
    cv2.imwrite(empty, np.zeros((480, 640), np.uint16))
    out = subprocess.run([sys.executable, TOOL, hand, empty], capture_output=True, text=True, check=True).stdout
    first, second = (json.loads(line) for line in out.strip().splitlines())
    assert {"file", "present", "u", "v", "xyz", "open", "confidence"} <= set(first)
    assert first["present"] and not first["open"]
    assert np.linalg.norm(np.array(first["xyz"]) - frame.truth.position) < 0.03
    assert second["file"] == empty and not second["present"]


def test_detect_hand_depth_unit_scales_the_counts(tmp_path):
    frame = render_scene(Scene(hand=HandPose((0.0, 0.0, 0.8))), rng=np.random.default_rng(2), with_rgb=False)
    path = str(tmp_path / "tenths.png")
    cv2.imwrite(path, (frame.depth_mm.astype(np.uint32) * 10).clip(0, 65535).astype(np.uint16))
    out = subprocess.run([sys.executable, TOOL, path, "--depth-unit", "0.1"], capture_output=True, text=True,
                         check=True).stdout
    assert abs(json.loads(out)["xyz"][2] - frame.truth.position[2]) < 0.03


def test_detect_hand_unreadable_input_is_one_line_and_exit_2(tmp_path):
    bad = tmp_path / "bad.png"
    bad.write_text("not an image")
    result = subprocess.run([sys.executable, TOOL, str(bad)], capture_output=True, text=True)
    assert result.returncode == 2
    assert len(result.stderr.strip().splitlines()) == 1 and "bad.png" in result.stderr


def test_detect_hand_with_a_missing_model_file_is_one_line_naming_the_parameter_and_exit_2(tmp_path):
    config = tmp_path / "detector.yaml"
    config.write_text(f"hand_detector:\n  openness_model: {tmp_path / 'gone.npz'}\n")
    image = str(tmp_path / "empty.png")
    cv2.imwrite(image, np.zeros((480, 640), np.uint16))
    result = subprocess.run([sys.executable, TOOL, image, "--config", str(config)], capture_output=True, text=True)
    assert result.returncode == 2 and result.stdout == ""
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "openness_model" in lines[0] and "gone.npz" in lines[0] and "builtin, none" in lines[0]
