"""The hardware safety layer's keep-out zones: their points on the arm's own kinematic chain from the URDF."""
from typing import Optional, Sequence

from jaco_hand_teleop.control.keep_out import KeepOut
from jaco_hand_teleop.control.keep_out_config import KeepOutConfig
from jaco_hand_teleop.errors import ConfigError, ModelError
from jaco_hand_teleop.kinematic_chain import KinematicChain
from jaco_hand_teleop.urdf_model import UrdfModel


def arm_keep_out(cfg: KeepOutConfig, model: UrdfModel, arm_joints: Sequence[str],
                 section: str = "keep_out") -> Optional[KeepOut]:
    """The zones on the chain ``base_link`` -> the first point (the tool), None when disabled. Raises ConfigError
    when the links are not on one chain or its movable joints are not ``arm_joints`` in that order."""
    if not cfg.enabled:
        return None
    try:
        chain = KinematicChain(model, cfg.base_link, cfg.points[0])
    except ModelError as exc:
        raise ConfigError(f"{section}: {exc}") from None
    if chain.joint_names != tuple(arm_joints):
        raise ConfigError(f"{section}.points: the chain {cfg.base_link} -> {cfg.points[0]} moves with "
                          f"{', '.join(chain.joint_names)}; the arm joints are {', '.join(arm_joints)}")
    return KeepOut.from_config(cfg, chain, section)
