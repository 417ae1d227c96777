"""The hardware contract every backend implements, modelled on ros_control's ``hardware_interface::RobotHW``.

A backend is created with the robot's limits, configured once with :meth:`RobotHW.init`, then driven by a loop
that calls :meth:`RobotHW.read` (fill :attr:`RobotHW.state` from the device) and :meth:`RobotHW.write` (send
:attr:`RobotHW.command`). Time is always passed in [s]; a backend never reads a clock. The command a backend sees
has already been filtered by :class:`~jaco_hw_interface.command_safety.CommandSafety` (limits, NaN rejection,
watchdog), so a backend only converts units and talks to its device. Errors are raised as
:class:`~jaco_hand_teleop.errors.HardwareError` with a one-line message.
"""
import abc
import enum
from dataclasses import dataclass
from typing import Any, Dict, Optional

import numpy as np

from jaco_hand_teleop.errors import TeleopError
from jaco_hw_interface.robot_limits import RobotLimits


class CommandError(TeleopError, ValueError):
    """A command was refused (wrong size, not finite, arm on hold); the message says why."""


class CommandMode(enum.Enum):
    """What the arm part of a :class:`JointCommand` means."""

    VELOCITY = "velocity"  # follow ``velocity`` [rad/s]
    POSITION = "position"  # go to ``position`` [rad] within this period


@dataclass
class JointCommand:
    """The command of one cycle: the arm (velocity or position, see ``mode``) and the gripper closure. After the
    safety layer, ``velocity`` is always the one to apply (in POSITION mode the velocity that reaches ``position``
    in one period), so a velocity-only device can follow both modes."""

    mode: CommandMode
    velocity: np.ndarray   # [rad/s | m/s] arm joints, ``RobotLimits.arm`` order
    position: np.ndarray   # [rad | m] arm joints (used in POSITION mode)
    gripper: float         # [0 open .. 1 closed]

    @staticmethod
    def stop(arm_position: np.ndarray, gripper: float) -> "JointCommand":
        """The defined stop: zero joint velocity, gripper kept where it is commanded."""
        return JointCommand(CommandMode.VELOCITY, np.zeros(len(arm_position)), np.array(arm_position, float),
                            float(gripper))


@dataclass
class HardwareState:
    """What :meth:`RobotHW.read` measured: arm joints then fingers, each in ``RobotLimits`` order."""

    arm_position: np.ndarray      # [rad | m]
    arm_velocity: np.ndarray      # [rad/s | m/s]
    arm_effort: np.ndarray        # [N m | N]
    finger_position: np.ndarray   # [rad | m], URDF finger joint values
    finger_velocity: np.ndarray   # [rad/s | m/s]
    finger_effort: np.ndarray     # [N m | N]
    stamp: float = 0.0            # [s] time passed to the read that filled it

    @staticmethod
    def zeros(arm: int, fingers: int) -> "HardwareState":
        return HardwareState(*(np.zeros(n) for n in (arm, arm, arm, fingers, fingers, fingers)))


@dataclass(frozen=True)
class SceneObject:
    """A cube in a simulated scene."""

    position: np.ndarray  # [m] centre in the arm's base (world) frame
    size: float           # [m] edge


class RobotHW(abc.ABC):
    """Base class of the backends. Subclasses set ``Config`` to their frozen parameter dataclass."""

    Config: Any = None
    required_rate: Optional[float] = None  # [Hz] the only loop rate the device accepts, None = any

    def __init__(self, limits: RobotLimits, urdf_text: str):
        """``limits`` of the joints to drive, ``urdf_text`` the robot's description (for backends that need it)."""
        self.limits = limits
        self.urdf_text = urdf_text
        self.state = HardwareState.zeros(limits.arm.count, limits.fingers.count)
        self.command = JointCommand.stop(self.state.arm_position, 0.0)

    @abc.abstractmethod
    def init(self, config: Any, time: float) -> None:
        """Connect and configure the device with the backend's ``Config``; raises HardwareError on failure. After
        it returns, :meth:`read` works and the arm is at rest."""

    @abc.abstractmethod
    def read(self, time: float, period: float) -> None:
        """Fill :attr:`state` with the joint readings at ``time`` [s]; ``period`` [s] since the previous read."""

    @abc.abstractmethod
    def write(self, time: float, period: float) -> None:
        """Send :attr:`command` (already made safe) to the device."""

    def reconnect(self, time: float) -> None:
        """Re-establish a lost link without moving the arm; raises HardwareError while it cannot. The default
        has nothing to reconnect."""

    def close(self) -> None:
        """Release the device. The caller has written a stop command before."""

    def diagnostics(self) -> Dict[str, str]:
        """Backend-specific diagnostics (key -> value text) for /diagnostics; empty by default."""
        return {}

    def scene_objects(self) -> Dict[str, "SceneObject"]:
        """Name -> the objects a simulation knows about (for rviz, the demo report and tests); a real arm knows
        none."""
        return {}
