"""The shared safety layer applied before every ``write``, whatever the backend: NaN/inf rejection, the URDF's
velocity limits (a too fast velocity vector is scaled as a whole, keeping its direction), an acceleration limit on
the executed command, position limits that leave room to brake, the Cartesian keep-out zones (last, on the
command executed) and the command watchdog (pure Python)."""
from dataclasses import dataclass
from typing import Optional

import numpy as np

from jaco_hand_teleop.control.keep_out import KeepOut
from jaco_hand_teleop.control.motion_limits import limit_acceleration, scale_to_velocity_limits, stopping_bounds
from jaco_hw_interface.command_watchdog import CommandWatchdog
from jaco_hw_interface.robot_hw import CommandMode, HardwareState, JointCommand
from jaco_hw_interface.robot_limits import RobotLimits


@dataclass(frozen=True)
class SafetyReport:
    """Why the requested command was changed in one cycle (all False = passed through)."""

    stale: bool = False             # velocity command older than the watchdog timeout -> zero
    not_finite: bool = False        # NaN/inf in the request -> zero velocity / hold position / keep gripper
    velocity_clipped: bool = False  # a joint exceeded its velocity limit
    position_clipped: bool = False  # a joint would have left its position range (or could not brake before it)
    acceleration_limited: bool = False  # the change from the previous executed command was ramped
    keep_out: str = ""               # "<zone> (<link>)" a point would have come too close to, "" = none


class CommandSafety:
    """Turns the requested command into the one a backend may send. Every executed velocity is reached from the
    previous executed one at no more than ``acceleration_limit`` [rad/s^2] per joint (a velocity command's change
    is scaled as a whole), so a stop, whatever its cause, decelerates at that limit; only the position limits and
    the ``keep_out`` zones (None = none; their chain's joints are the arm joints in order) may brake harder.
    Position targets (trajectories) are approached per joint on the braking curve, without overshoot."""

    def __init__(self, limits: RobotLimits, watchdog: CommandWatchdog, acceleration_limit: float,
                 keep_out: Optional[KeepOut] = None):
        if not acceleration_limit > 0:
            raise ValueError(f"acceleration limit must be > 0 rad/s^2, got {acceleration_limit!r}")
        self.limits = limits
        self.watchdog = watchdog
        self.acceleration_limit = float(acceleration_limit)
        self.keep_out = keep_out
        self._last_gripper = 0.0
        self._executed: Optional[np.ndarray] = None  # [rad/s] the last executed arm velocity, None = take measured

    def restart(self) -> None:
        """Ramp the next command from the measured velocity (after a fault, when no command was executed)."""
        self._executed = None

    def apply(self, request: JointCommand, state: HardwareState, time: float, period: float):
        """The safe command for this cycle and a :class:`SafetyReport`. ``period`` [s] > 0 is the time until the
        next write: positions are bounded to what the joint can still brake from before its limit."""
        arm = self.limits.arm
        q = np.asarray(state.arm_position, float)
        if self._executed is None or self._executed.shape != q.shape:
            self._executed = np.array(state.arm_velocity, float)
        stale = not_finite = outside = False
        gripper = float(request.gripper)
        if np.isfinite(gripper):
            gripper = float(np.clip(gripper, 0.0, 1.0))
            self._last_gripper = gripper
        else:
            not_finite, gripper = True, self._last_gripper
        a = self.acceleration_limit
        # a backend that ramps from one command to the next over the period (or lags by it) covers up to
        # (change of command)·T/2 more than the commands do, at most min(a·T, 2·limit)·T/2: the position limits are
        # kept by that much (0.75 mrad at 15 rad/s^2 and 10 ms)
        margin = np.minimum(0.5 * a * period, arm.velocity) * period
        if request.mode is CommandMode.VELOCITY:
            desired = np.asarray(request.velocity, float)
            if not self.watchdog.fresh(time):
                stale, desired = True, np.zeros(arm.count)
            elif desired.shape != (arm.count,) or not np.all(np.isfinite(desired)):
                not_finite, desired = True, np.zeros(arm.count)
            limited, _ = scale_to_velocity_limits(desired, arm.velocity)   # as a whole: the direction is kept
            # the change as a whole too, so the direction turns smoothly; (1 + 1e-9): a change of exactly a·T in
            # floating point (0.1 + 2.8e-17) is not scaled down to leave a residue
            ramped = limit_acceleration(limited, self._executed, a * (1 + 1e-9), period)
        else:
            target = np.asarray(request.position, float)
            if target.shape != (arm.count,) or not np.all(np.isfinite(target)):
                not_finite, target = True, q.copy()
            inside = np.clip(target, arm.lower + margin, arm.upper - margin)
            outside = bool(np.any((target < arm.lower) | (target > arm.upper)))
            # towards the target no faster than the joint can still stop on it (one bound is 0, the other that speed)
            desired = sum(stopping_bounds(q, inside, inside, 0.0, a, period))
            # per joint: each joint keeps its own braking curve to its own target
            limited = np.clip(desired, -arm.velocity, arm.velocity)
            ramped = np.clip(limited, self._executed - a * period, self._executed + a * period)
        # never closer to a position limit than the joint can brake from (continuous joints have +-inf limits)
        lowest, highest = stopping_bounds(q, arm.lower, arm.upper, margin, a, period)
        bounded = np.clip(ramped, lowest, highest)
        kept_out, executed = "", bounded
        if self.keep_out is not None:   # a point near a zone loses its motion towards it (within the bounds)
            executed, kept_out = self.keep_out.limit(q, bounded, period, np.maximum(lowest, -arm.velocity),
                                                     np.minimum(highest, arm.velocity))
        self._executed = executed
        report = SafetyReport(stale, not_finite, bool(np.any(limited != desired)),
                              outside or bool(np.any(bounded != ramped)), bool(np.any(ramped != limited)), kept_out)
        return JointCommand(request.mode, executed, q + executed * period, gripper), report
