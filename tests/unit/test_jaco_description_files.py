"""The committed URDFs are what the generator makes, pass urdfdom's check_urdf, and weigh what the real arm does."""
import subprocess
import sys
import os

import pytest

from jaco_description.dh_parameters import VARIANTS
from jaco_description.model_paths import urdf_path
from jaco_hand_teleop.urdf_model import load_urdf_file

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
GENERATOR = os.path.join(ROOT, "src", "jaco_description", "scripts", "generate_urdf")


def test_committed_urdfs_are_not_stale():
    result = subprocess.run([sys.executable, GENERATOR, "--check"], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr


@pytest.mark.parametrize("variant", sorted(VARIANTS))
def test_check_urdf_accepts(variant):
    result = subprocess.run(["check_urdf", urdf_path(variant)], capture_output=True, text=True)
    assert result.returncode == 0 and "Successfully Parsed XML" in result.stdout, result.stdout + result.stderr


@pytest.mark.parametrize("variant", sorted(VARIANTS))
def test_names_and_total_mass(variant):
    import xml.etree.ElementTree as ET
    root = ET.parse(urdf_path(variant)).getroot()
    total = sum(float(m.get("value")) for m in root.iter("mass"))
    assert total == pytest.approx(5.6, abs=0.01)
    model = load_urdf_file(urdf_path(variant))
    expected_links = {"root", "j2n6s300_link_base", "j2n6s300_end_effector"} | \
        {f"j2n6s300_link_{k}" for k in range(1, 7)} | {f"j2n6s300_link_finger_{k}" for k in range(1, 4)}
    assert set(model.links) == expected_links
    for k in range(1, 4):
        finger = model.joints[f"j2n6s300_joint_finger_{k}"]
        assert finger.type == "revolute" and finger.lower == 0.0 and finger.upper > 1.0
