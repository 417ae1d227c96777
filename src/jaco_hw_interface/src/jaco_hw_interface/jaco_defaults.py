"""Kinova Jaco2 (j2n6s300) defaults shared by the node's and the backends' parameters."""
from jaco_description.dh_parameters import HOME

JACO_ARM_JOINTS = tuple(f"j2n6s300_joint_{i}" for i in range(1, 7))
JACO_FINGER_JOINTS = tuple(f"j2n6s300_joint_finger_{i}" for i in range(1, 4))
KINOVA_HOME = HOME  # [rad] Kinova's home position, URDF = API angles
