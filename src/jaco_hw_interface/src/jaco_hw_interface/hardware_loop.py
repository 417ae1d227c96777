"""One control cycle around a backend: read -> pick the request (velocity, trajectory, hold) -> make it safe ->
write, plus the hold/resume/home state machine and the fault/reconnect handling (pure, time passed in)."""
import enum
import math
from dataclasses import dataclass
from typing import Dict, Optional, Sequence, Tuple

import numpy as np

from jaco_hand_teleop.control.keep_out import KeepOut
from jaco_hand_teleop.errors import ConfigError, HardwareError
from jaco_hw_interface.command_safety import CommandSafety, SafetyReport
from jaco_hw_interface.command_watchdog import CommandWatchdog
from jaco_hw_interface.hw_interface_config import HwInterfaceConfig
from jaco_hw_interface.joint_trajectory_plan import JointTrajectoryPlan, homing_plan
from jaco_hw_interface.robot_hw import CommandError, CommandMode, JointCommand, RobotHW


GOAL_TOLERANCE = 1e-4  # [rad | m] a trajectory ends when every joint is this close to its goal (it brakes onto it)
SETTLE_TIME = 0.5      # [s] or this long after its end time (a blocked joint does not keep it alive)


class LoopMode(enum.Enum):
    RUNNING = "running"   # commands are followed
    HOLDING = "holding"   # stopped; motion commands are refused until resume
    FAULT = "fault"       # the device failed; stopped, reconnecting


@dataclass(frozen=True)
class CycleResult:
    """What one :meth:`HardwareLoop.update` did."""

    mode: LoopMode
    command: JointCommand      # what was written (a stop in HOLDING and FAULT)
    report: SafetyReport       # how the safety layer changed the request
    fault: str = ""            # the error of this cycle, "" when none


class HardwareLoop:
    """Owns an initialised backend and feeds it safe commands. Velocity commands go stale after
    ``watchdog_timeout`` [s]; trajectories (and homing) run to their end and ignore velocity commands meanwhile;
    every stop is a zero-velocity command with the gripper kept, reached at ``acceleration_limit`` [rad/s^2] (a
    fault stops at once: the device takes no more commands). A velocity command with a joint beyond
    ``absurd_velocity_factor`` times its limit is refused, a smaller excess is scaled to the limits. The safety
    layer keeps the ``keep_out`` zones (None = none) on every executed command."""

    def __init__(self, backend: RobotHW, watchdog_timeout: float, home: Sequence[float],
                 homing_speed_fraction: float, reconnect_interval: float,
                 acceleration_limit: float = HwInterfaceConfig.acceleration_limit,
                 absurd_velocity_factor: float = HwInterfaceConfig.absurd_velocity_factor,
                 keep_out: Optional[KeepOut] = None):
        limits = backend.limits
        if len(home) != limits.arm.count:
            raise ConfigError(f"home has {len(home)} values, the arm has {limits.arm.count} joints")
        outside = limits.arm.outside(home)
        if outside:
            raise ConfigError(f"home: {outside} (the URDF's limits)")
        self.backend = backend
        self.limits = limits
        self.watchdog = CommandWatchdog(watchdog_timeout)
        self.safety = CommandSafety(limits, self.watchdog, acceleration_limit, keep_out)
        self.absurd_velocity_factor = float(absurd_velocity_factor)
        self.home_position = np.asarray(home, float)
        self.homing_speed_fraction = float(homing_speed_fraction)
        self.reconnect_interval = float(reconnect_interval)
        self.mode = LoopMode.RUNNING
        self.plan: Optional[JointTrajectoryPlan] = None
        self.counters: Dict[str, int] = dict(rejected_commands=0, faults=0, reconnects=0)
        self.last_fault = ""
        self._velocity = np.zeros(limits.arm.count)
        self._gripper = limits.closure(backend.state.finger_position)
        self._next_reconnect = -math.inf
        self._plan_started = False
        self._plan_start_at: Optional[float] = None

    # ---- commands (from the node's callbacks) ----
    def _refuse(self, message: str):
        self.counters["rejected_commands"] += 1
        raise CommandError(message)

    def _require_running(self, what: str) -> None:
        if self.mode is LoopMode.HOLDING:
            self._refuse(f"{what} refused: the arm is on hold (call resume)")
        if self.mode is LoopMode.FAULT:
            self._refuse(f"{what} refused: hardware fault ({self.last_fault})")

    def command_velocity(self, velocity: Sequence[float], time: float) -> None:
        """Joint velocities [rad/s] in arm joint order, received at ``time`` [s]. Raises CommandError."""
        v = np.asarray(velocity, float)
        self._require_running("velocity command")
        if v.shape != (self.limits.arm.count,):
            self._refuse(f"velocity command has {v.size} values, expected {self.limits.arm.count} for joints "
                         + ", ".join(self.limits.arm.names))
        if not np.all(np.isfinite(v)):
            self._refuse("velocity command contains NaN or inf: ignored (the watchdog will stop the arm)")
        excess = np.abs(v) / (self.absurd_velocity_factor * self.limits.arm.velocity)
        if np.any(excess > 1.0):
            j = int(np.argmax(excess))
            self._refuse(f"velocity command refused: {self.limits.arm.names[j]} at {v[j]:.4g} rad/s is more than "
                         f"{self.absurd_velocity_factor:g} x its limit {self.limits.arm.velocity[j]:g} rad/s "
                         "(the watchdog will stop the arm)")
        if self.plan is not None:
            self._refuse("velocity command ignored: a trajectory is running")
        self._velocity = v
        self.watchdog.feed(time)

    def command_trajectory(self, joint_names: Sequence[str], points: Sequence[Tuple[float, Sequence[float]]],
                           time: float, start_time: Optional[float] = None) -> None:
        """Follow (time_from_start [s], positions [rad]) points from the current position, from the first cycle
        after ``time`` [s], or from ``start_time`` [s] when that is later (the arm holds still until then; an
        earlier one is treated as now: the arm never jumps into a trajectory already under way).
        ``joint_names`` must name every arm joint once (any order). Raises CommandError."""
        self._require_running("trajectory")
        arm = self.limits.arm.names
        if sorted(joint_names) != sorted(arm):
            self._refuse("trajectory joint_names must be exactly the arm joints " + ", ".join(arm)
                         + f"; got {', '.join(joint_names) or 'none'}")
        order = [list(joint_names).index(name) for name in arm]
        try:
            reordered = [(t, [p[i] for i in order]) for t, p in points]
            plan = JointTrajectoryPlan(time, self.backend.state.arm_position, reordered)
            plan.require_within(self.limits.arm)
        except IndexError:
            self._refuse(f"trajectory points need {len(arm)} positions each")
        except CommandError as exc:
            self._refuse(str(exc))
        self.plan, self._plan_started, self._plan_start_at = plan, False, start_time

    def command_gripper(self, closure: float) -> None:
        """Gripper closure [0 open .. 1 closed] (clamped). Raises CommandError."""
        self._require_running("gripper command")
        if not math.isfinite(closure):
            self._refuse(f"gripper command {closure!r} is not a number in [0, 1]")
        self._gripper = float(np.clip(closure, 0.0, 1.0))

    def home(self, time: float) -> float:
        """Start the move to the home position; returns its duration [s]. Raises CommandError."""
        self._require_running("home")
        self.plan = homing_plan(time, self.backend.state.arm_position, self.home_position,
                                self.limits.arm.velocity, self.limits.arm.continuous, self.homing_speed_fraction)
        self._plan_started, self._plan_start_at = False, None
        return self.plan.end_time - time

    def hold(self) -> None:
        """Stop now and refuse motion until :meth:`resume`."""
        if self.mode is LoopMode.RUNNING:
            self.mode = LoopMode.HOLDING
        self._stop_requests()

    def resume(self) -> None:
        """Leave HOLDING; the arm moves again only on a fresh command. Raises CommandError while in FAULT."""
        if self.mode is LoopMode.FAULT:
            raise CommandError(f"cannot resume: hardware fault ({self.last_fault}); reconnecting")
        self.mode = LoopMode.RUNNING
        self._stop_requests()

    def _stop_requests(self) -> None:
        self.plan = None
        self._velocity = np.zeros(self.limits.arm.count)
        self.watchdog.reset()

    # ---- the cycle ----
    def _request(self, time: float, period: float) -> JointCommand:
        q = self.backend.state.arm_position
        if self.mode is not LoopMode.RUNNING:
            return JointCommand.stop(q, self._gripper)
        if self.plan is not None:
            if not self._plan_started:  # the plan's clock starts at the first cycle that follows it, or later
                # when stamped for later (until then it holds its start position)
                self.plan.start_time, self._plan_started = max(time, self._plan_start_at or time), True
            arrived = np.all(np.abs(self.plan.goal - np.asarray(q, float)) <= GOAL_TOLERANCE)
            if self.plan.done(time) and (arrived or self.plan.done(time - SETTLE_TIME)):
                self.plan = None
                self.watchdog.reset()  # a velocity command older than the trajectory must not resume
            else:
                target = self.plan.sample(time + period)
                return JointCommand(CommandMode.POSITION, np.zeros(len(q)), target, self._gripper)
        return JointCommand(CommandMode.VELOCITY, self._velocity.copy(), np.array(q, float), self._gripper)

    def update(self, time: float, period: float) -> CycleResult:
        """Run one read -> write cycle at ``time`` [s]; ``period`` [s] > 0 is the nominal cycle time. Never raises a
        HardwareError: a failure stops the arm and switches to FAULT, from which it reconnects every
        ``reconnect_interval`` [s] into HOLDING."""
        if self.mode is LoopMode.FAULT:
            self._try_reconnect(time)
            if self.mode is LoopMode.FAULT:  # no device access while the link is down
                return CycleResult(self.mode, JointCommand.stop(self.backend.state.arm_position, self._gripper),
                                   SafetyReport(stale=True), self.last_fault)
            self.safety.restart()  # reconnected: ramp from what the arm does now
        try:
            self.backend.read(time, period)
            request = self._request(time, period)
            command, report = self.safety.apply(request, self.backend.state, time, period)
            self.backend.command = command
            self.backend.write(time, period)
        except HardwareError as exc:
            return self._enter_fault(str(exc), time)
        return CycleResult(self.mode, command, report)

    def _enter_fault(self, message: str, time: float) -> CycleResult:
        if self.mode is not LoopMode.FAULT:
            self.counters["faults"] += 1
            self._next_reconnect = time + self.reconnect_interval
        self.mode, self.last_fault = LoopMode.FAULT, message
        self._stop_requests()
        stop = JointCommand.stop(self.backend.state.arm_position, self._gripper)
        self.backend.command = stop
        try:
            self.backend.write(time, 0.0)
        except HardwareError:
            pass  # the link is down: the device's own stream has stopped, which stops it
        return CycleResult(self.mode, stop, SafetyReport(stale=True), message)

    def _try_reconnect(self, time: float) -> None:
        if time < self._next_reconnect:
            return
        self._next_reconnect = time + self.reconnect_interval
        try:
            self.backend.reconnect(time)
        except HardwareError as exc:
            self.last_fault = str(exc)
            return
        self.counters["reconnects"] += 1
        self.mode = LoopMode.HOLDING

    def shutdown(self, time: float) -> None:
        """The defined stop on exit: write zero velocity (best effort), then release the device."""
        self._stop_requests()
        self.mode = LoopMode.HOLDING
        self.backend.command = JointCommand.stop(self.backend.state.arm_position, self._gripper)
        try:
            self.backend.write(time, 0.0)
        finally:
            self.backend.close()
