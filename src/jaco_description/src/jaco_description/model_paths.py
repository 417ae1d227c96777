"""Where the committed URDF files of the Jaco models are."""
import os

from jaco_description.dh_parameters import VARIANTS

URDF_DIR = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "urdf"))
DEFAULT_VARIANT = "j2n6s300"
BASE_LINK = "j2n6s300_link_base"
TIP_LINK = "j2n6s300_end_effector"


def urdf_path(variant: str = DEFAULT_VARIANT) -> str:
    """Path of the committed URDF of ``variant`` (one of VARIANTS)."""
    if variant not in VARIANTS:
        raise ValueError(f"unknown Jaco variant {variant!r}; choose one of " + ", ".join(VARIANTS))
    return os.path.join(URDF_DIR, f"{variant}.urdf")
