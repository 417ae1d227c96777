"""Which URDF the regulator uses: a jaco_description variant name or a file path."""
import os

from jaco_description.dh_parameters import VARIANTS
from jaco_description.model_paths import urdf_path
from jaco_hand_teleop.errors import ConfigError
from jaco_hand_teleop.kinematic_chain import KinematicChain


def urdf_file(spec: str) -> str:
    """Path of the URDF named by ``spec``: one of jaco_description's variants, or an existing file."""
    if spec in VARIANTS:
        return urdf_path(spec)
    if os.path.isfile(spec):
        return spec
    raise ConfigError(f"urdf: {spec!r} is neither a Jaco variant ({', '.join(VARIANTS)}) nor an existing file")


def load_chain(spec: str, base_link: str, tip_link: str) -> KinematicChain:
    """The chain ``base_link`` -> ``tip_link`` of the URDF named by ``spec`` (raises ConfigError / ModelError)."""
    return KinematicChain.from_urdf_file(urdf_file(spec), base_link, tip_link)
