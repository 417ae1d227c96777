"""Arm models and the default IK settings shared by the regulator's unit tests and benches: the Jaco2, a 3-DOF
test arm, and arms nobody here wrote (pybullet_data's KUKA iiwa, Franka Panda, xArm6, a Panda cut after joint 5,
the planar pendulum5), plus the Jaco with fast joints (URDF velocity limits 3-10 rad/s)."""
import os
import re

import numpy as np
import pybullet_data

from jaco_description.model_paths import BASE_LINK, TIP_LINK, urdf_path
from jaco_hand_teleop.config_loading import load_config
from jaco_hand_teleop.control.regulator_config import RegulatorConfig
from jaco_hand_teleop.kinematic_chain import KinematicChain

JACO_HOME = np.array([4.8047, 2.9248, 1.0020, 4.2032, 1.4458, 1.3233])  # Kinova's home [rad]
ARM_3DOF_URDF = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "arm_3dof.urdf")
IK_SETTINGS = load_config(RegulatorConfig, {}).ik_settings()   # the regulator's default velocity-IK tuning
DATA = pybullet_data.getDataPath()
IIWA_URDF = os.path.join(DATA, "kuka_iiwa", "model.urdf")
FAST_JACO_SPEEDS = (10.0, 8.0, 6.0, 5.0, 4.0, 3.0)   # [rad/s] joints 1-6 of the fast Jaco


def jaco_chain() -> KinematicChain:
    return KinematicChain.from_urdf_file(urdf_path("j2n6s300"), BASE_LINK, TIP_LINK)


def arm_3dof_chain() -> KinematicChain:
    return KinematicChain.from_urdf_file(ARM_3DOF_URDF, "base", "tool")


def arm_7dof_chain() -> KinematicChain:
    return KinematicChain.from_urdf_file(IIWA_URDF, "lbr_iiwa_link_0", "lbr_iiwa_link_7")


def _read(path: str):
    def text() -> str:
        with open(path, encoding="utf-8") as stream:
            return stream.read()
    return text


def fast_jaco_urdf() -> str:
    """The Jaco2's URDF with its arm joints' velocity limits replaced by FAST_JACO_SPEEDS."""
    text = _read(urdf_path("j2n6s300"))()
    for joint, speed in enumerate(FAST_JACO_SPEEDS, start=1):
        text = re.sub(rf'(<joint name="j2n6s300_joint_{joint}".*?velocity=")[^"]*', rf"\g<1>{speed}", text,
                      count=1, flags=re.S)
    return text


def fast_jaco_chain() -> KinematicChain:
    return KinematicChain.from_urdf_string(fast_jaco_urdf(), BASE_LINK, TIP_LINK)


PANDA_URDF = os.path.join(DATA, "franka_panda", "panda.urdf")
ARM_MODELS = {   # name -> (URDF text factory, base link, tip link): arms nobody here wrote, and the Jaco
    "jaco": (_read(urdf_path("j2n6s300")), BASE_LINK, TIP_LINK),
    "jaco_fast_joints": (fast_jaco_urdf, BASE_LINK, TIP_LINK),
    "iiwa": (_read(IIWA_URDF), "lbr_iiwa_link_0", "lbr_iiwa_link_7"),
    "panda": (_read(PANDA_URDF), "panda_link0", "panda_link8"),
    "panda_5dof": (_read(PANDA_URDF), "panda_link0", "panda_link5"),
    "xarm6": (_read(os.path.join(DATA, "xarm", "xarm6_robot.urdf")), "link_base", "link6"),
    "pendulum5": (_read(os.path.join(DATA, "pendulum5.urdf")), "world", "link4"),
}
# name -> chain factory: arms for the guarantee tests, bench_regulator_paths.py and bench_go_to_pose.py
FAST_ARMS = {name: (lambda spec=spec: KinematicChain.from_urdf_string(spec[0](), spec[1], spec[2]))
             for name, spec in ARM_MODELS.items()}
