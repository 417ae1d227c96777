"""The shared safety layer applied before every ``write``, whatever the backend: NaN/inf rejection, the URDF's
position and velocity limits (a too fast velocity vector is scaled as a whole, keeping its direction), and the
command watchdog (pure Python)."""
from dataclasses import dataclass

import numpy as np

from jaco_hand_teleop.control.motion_limits import scale_to_velocity_limits
from jaco_hw_interface.command_watchdog import CommandWatchdog
from jaco_hw_interface.robot_hw import CommandMode, HardwareState, JointCommand
from jaco_hw_interface.robot_limits import RobotLimits


@dataclass(frozen=True)
class SafetyReport:
    """Why the requested command was changed in one cycle (all False = passed through)."""

    stale: bool = False             # velocity command older than the watchdog timeout -> zero
    not_finite: bool = False        # NaN/inf in the request -> zero velocity / hold position / keep gripper
    velocity_clipped: bool = False  # a joint exceeded its velocity limit
    position_clipped: bool = False  # a joint would have left its position range


class CommandSafety:
    """Turns the requested command into the one a backend may send."""

    def __init__(self, limits: RobotLimits, watchdog: CommandWatchdog):
        self.limits = limits
        self.watchdog = watchdog
        self._last_gripper = 0.0

    def apply(self, request: JointCommand, state: HardwareState, time: float, period: float):
        """The safe command for this cycle and a :class:`SafetyReport`. ``period`` [s] > 0 is the time until the
        next write: positions are bounded to what the velocity limits reach in it."""
        arm = self.limits.arm
        q = np.asarray(state.arm_position, float)
        stale = not_finite = v_clip = p_clip = False
        gripper = float(request.gripper)
        if np.isfinite(gripper):
            gripper = float(np.clip(gripper, 0.0, 1.0))
            self._last_gripper = gripper
        else:
            not_finite, gripper = True, self._last_gripper
        if request.mode is CommandMode.VELOCITY:
            velocity = np.asarray(request.velocity, float)
            if not self.watchdog.fresh(time):
                stale, velocity = True, np.zeros(arm.count)
            elif velocity.shape != (arm.count,) or not np.all(np.isfinite(velocity)):
                not_finite, velocity = True, np.zeros(arm.count)
            limited, _ = scale_to_velocity_limits(velocity, arm.velocity)   # as a whole: the direction is kept
            # never drive past a position limit within this period (continuous joints have +-inf limits)
            reach_low, reach_high = (arm.lower - q) / period, (arm.upper - q) / period
            bounded = np.clip(limited, np.minimum(reach_low, 0.0), np.maximum(reach_high, 0.0))
            v_clip, p_clip = bool(np.any(limited != velocity)), bool(np.any(bounded != limited))
            return JointCommand(CommandMode.VELOCITY, bounded, q.copy(), gripper), \
                SafetyReport(stale, not_finite, v_clip, p_clip)
        target = np.asarray(request.position, float)
        if target.shape != (arm.count,) or not np.all(np.isfinite(target)):
            not_finite, target = True, q.copy()
        inside = np.clip(target, arm.lower, arm.upper)
        step = np.clip(inside - q, -arm.velocity * period, arm.velocity * period)
        p_clip = bool(np.any(inside != target))
        v_clip = bool(np.any(np.abs(inside - q) > arm.velocity * period))
        return JointCommand(CommandMode.POSITION, step / period, q + step, gripper), \
            SafetyReport(stale, not_finite, v_clip, p_clip)
