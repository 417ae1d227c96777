"""Where the regulator's arm model comes from: a variant, a file, or the robot_description parameter's text."""
import numpy as np
import pytest

from jaco_description.model_paths import urdf_path
from jaco_hand_teleop.control.arm_model_source import load_chain
from jaco_hand_teleop.errors import ConfigError

BASE, TIP = "j2n6s300_link_base", "j2n6s300_end_effector"


def test_robot_description_text_gives_the_same_arm_as_its_file():
    with open(urdf_path("jaco_v1")) as f:
        text = f.read()
    from_param = load_chain("robot_description", BASE, TIP, robot_description=lambda: text)
    from_file = load_chain(urdf_path("jaco_v1"), BASE, TIP)
    q = np.random.default_rng(0).uniform(-3, 3, 6)
    np.testing.assert_allclose(from_param.fk(q), from_file.fk(q), atol=1e-12)
    assert not np.allclose(load_chain("j2n6s300", BASE, TIP).fk(q), from_file.fk(q), atol=1e-3)  # a different arm


@pytest.mark.parametrize("reader", [None, lambda: None, lambda: ""])
def test_missing_robot_description_is_one_clear_error(reader):
    with pytest.raises(ConfigError, match="robot_description: the parameter is not set"):
        load_chain("robot_description", BASE, TIP, robot_description=reader)


def test_unknown_spec_lists_the_choices():
    with pytest.raises(ConfigError, match="robot_description, a Jaco variant .*j2n6s300"):
        load_chain("no_such_arm", BASE, TIP)
