"""Arm models and the default IK settings shared by the regulator's unit tests: the Jaco2, a 3-DOF test arm and a 7-DOF arm (KUKA iiwa)."""
import os

import numpy as np
import pybullet_data

from jaco_description.model_paths import BASE_LINK, TIP_LINK, urdf_path
from jaco_hand_teleop.config_loading import load_config
from jaco_hand_teleop.control.regulator_config import RegulatorConfig
from jaco_hand_teleop.kinematic_chain import KinematicChain

JACO_HOME = np.array([4.8047, 2.9248, 1.0020, 4.2032, 1.4458, 1.3233])  # Kinova's home [rad]
ARM_3DOF_URDF = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "arm_3dof.urdf")
IK_SETTINGS = load_config(RegulatorConfig, {}).ik_settings()   # the regulator's default velocity-IK tuning
IIWA_URDF = os.path.join(pybullet_data.getDataPath(), "kuka_iiwa", "model.urdf")


def jaco_chain() -> KinematicChain:
    return KinematicChain.from_urdf_file(urdf_path("j2n6s300"), BASE_LINK, TIP_LINK)


def arm_3dof_chain() -> KinematicChain:
    return KinematicChain.from_urdf_file(ARM_3DOF_URDF, "base", "tool")


def arm_7dof_chain() -> KinematicChain:
    return KinematicChain.from_urdf_file(IIWA_URDF, "lbr_iiwa_link_0", "lbr_iiwa_link_7")
