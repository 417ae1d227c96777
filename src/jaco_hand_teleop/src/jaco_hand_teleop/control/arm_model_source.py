"""Which URDF the regulator uses: a jaco_description variant name, a file path, or the robot_description
parameter that robot_state_publisher reads (so that the regulator controls the arm tf shows)."""
import os
from typing import Callable, Optional

from jaco_description.dh_parameters import VARIANTS
from jaco_description.model_paths import urdf_path
from jaco_hand_teleop.errors import ConfigError
from jaco_hand_teleop.kinematic_chain import KinematicChain

ROBOT_DESCRIPTION = "robot_description"  # the spec that names the parameter


def urdf_file(spec: str) -> str:
    """Path of the URDF named by ``spec``: one of jaco_description's variants, or an existing file."""
    if spec in VARIANTS:
        return urdf_path(spec)
    if os.path.isfile(spec):
        return spec
    raise ConfigError(f"urdf: {spec!r} is neither {ROBOT_DESCRIPTION}, a Jaco variant ({', '.join(VARIANTS)}) "
                      f"nor an existing file")


def load_chain(spec: str, base_link: str, tip_link: str,
               robot_description: Optional[Callable[[], Optional[str]]] = None) -> KinematicChain:
    """The chain ``base_link`` -> ``tip_link`` of the URDF named by ``spec`` (raises ConfigError / ModelError).
    ``spec`` "robot_description" takes the URDF text that ``robot_description()`` returns (the node reads the
    parameter; None or "" when it is not set)."""
    if spec == ROBOT_DESCRIPTION:
        xml_text = robot_description() if robot_description is not None else None
        if not xml_text:
            raise ConfigError(f"urdf: {ROBOT_DESCRIPTION}: the parameter is not set (load the URDF into it, as "
                              f"launch/demo.launch does, or name a Jaco variant ({', '.join(VARIANTS)}) or a file)")
        return KinematicChain.from_urdf_string(xml_text, base_link, tip_link)
    return KinematicChain.from_urdf_file(urdf_file(spec), base_link, tip_link)
