"""Kinova Jaco2 (j2n6s300) defaults shared by the node's and the backends' parameters."""

JACO_ARM_JOINTS = tuple(f"j2n6s300_joint_{i}" for i in range(1, 7))
JACO_FINGER_JOINTS = tuple(f"j2n6s300_joint_finger_{i}" for i in range(1, 4))
KINOVA_HOME = (4.8047, 2.9248, 1.0020, 4.2032, 1.4458, 1.3233)  # [rad] Kinova's home position, URDF = API angles
