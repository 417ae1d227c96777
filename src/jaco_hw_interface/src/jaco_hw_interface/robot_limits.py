"""The limits the safety layer enforces, taken from the URDF: arm joints and gripper fingers (pure Python)."""
import math
from dataclasses import dataclass
from typing import Sequence, Tuple

import numpy as np

from jaco_hand_teleop.errors import ModelError
from jaco_hand_teleop.urdf_model import UrdfModel


@dataclass(frozen=True)
class JointLimits:
    """Limits of an ordered group of joints [rad | m, rad/s | m/s, N m | N]; continuous joints have +-inf."""

    names: Tuple[str, ...]
    lower: np.ndarray
    upper: np.ndarray
    velocity: np.ndarray
    effort: np.ndarray
    continuous: np.ndarray  # bool per joint

    @staticmethod
    def from_urdf(model: UrdfModel, names: Sequence[str], role: str) -> "JointLimits":
        """Limits of ``names`` (in that order) from ``model``. Raises ModelError naming a missing or fixed joint
        and listing the movable joints of the model."""
        movable = [j.name for j in model.joints.values() if j.movable]
        joints = []
        for name in names:
            joint = model.joints.get(name)
            if joint is None or not joint.movable:
                raise ModelError(f"{role} joint {name!r} is not a movable joint of robot {model.name!r}; "
                                 "its movable joints are: " + ", ".join(movable))
            joints.append(joint)
        return JointLimits(names=tuple(names), lower=np.array([j.lower for j in joints], float),
                           upper=np.array([j.upper for j in joints], float),
                           velocity=np.array([j.velocity for j in joints], float),
                           effort=np.array([j.effort for j in joints], float),
                           continuous=np.array([j.type == "continuous" for j in joints], bool))

    @property
    def count(self) -> int:
        return len(self.names)

    def outside(self, positions: Sequence[float]) -> str:
        """"" when every one of ``positions`` [rad | m] (this group's order) is within its limits, else the first
        that is not, as "<joint> = <value> is outside [<lower>, <upper>]"."""
        for name, value, low, high in zip(self.names, positions, self.lower, self.upper):
            if not low <= value <= high:
                return f"{name} = {value:g} is outside [{low:g}, {high:g}]"
        return ""


@dataclass(frozen=True)
class RobotLimits:
    """The arm joints (the velocity command's order) and the gripper's fingers of one robot."""

    arm: JointLimits
    fingers: JointLimits

    @staticmethod
    def from_urdf(model: UrdfModel, arm_joints: Sequence[str], finger_joints: Sequence[str]) -> "RobotLimits":
        """Raises ModelError when a joint is missing or a finger joint has no finite range."""
        fingers = JointLimits.from_urdf(model, finger_joints, "finger")
        for name, low, high in zip(fingers.names, fingers.lower, fingers.upper):
            if not (math.isfinite(low) and math.isfinite(high)):
                raise ModelError(f"finger joint {name!r} needs finite limits (0 = open .. upper = closed)")
        return RobotLimits(arm=JointLimits.from_urdf(model, arm_joints, "arm"), fingers=fingers)

    def finger_positions(self, closure: float) -> np.ndarray:
        """Finger joint positions [rad | m] for a gripper closure in [0 open .. 1 closed] (linear, clamped)."""
        c = float(np.clip(closure, 0.0, 1.0))
        return self.fingers.lower + c * (self.fingers.upper - self.fingers.lower)

    def closure(self, finger_positions: Sequence[float]) -> float:
        """The mean gripper closure [0 open .. 1 closed] of the measured ``finger_positions`` [rad | m]."""
        span = np.where(self.fingers.upper > self.fingers.lower, self.fingers.upper - self.fingers.lower, 1.0)
        return float(np.clip(np.mean((np.asarray(finger_positions, float) - self.fingers.lower) / span), 0.0, 1.0))
