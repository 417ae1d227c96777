"""The regulator step (thesis ch. 2.2.2, 5.2): joint state + latest hand observation + time -> joint velocity
command, gripper command and status. Pure: no rospy, time is passed in, the arm model is any object with the
:class:`~jaco_hand_teleop.kinematic_chain.KinematicChain` API (pose_and_jacobian, jacobian, lower, upper,
velocity_limits, dof).

Every path that is not "engaged with good input" ends in :meth:`Regulator._stop`: a controlled deceleration at
``stop_deceleration`` to zero (IEC 60204-1 stop category 2). After a stop or a stall the command restarts from
the arm's measured velocity. The output never contains NaN."""
from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.control.camera_mapping import CameraMapping
from jaco_hand_teleop.control.controllers import make_controller
from jaco_hand_teleop.control.engage_state_machine import EngagePhase, EngageStateMachine
from jaco_hand_teleop.control.hand_input_timing import HandInputTiming
from jaco_hand_teleop.control.hand_plausibility import HandPlausibility
from jaco_hand_teleop.control.joystick_speed_law import joystick_velocity
from jaco_hand_teleop.control.keep_out import KeepOut
from jaco_hand_teleop.control.motion_limits import cap_speed, limit_acceleration, limit_command, stopping_bounds
from jaco_hand_teleop.control.one_euro_filter import OneEuroFilter
from jaco_hand_teleop.control.open_close_hysteresis import OpenCloseHysteresis
from jaco_hand_teleop.control.orientation_smoother import OrientationSmoother
from jaco_hand_teleop.control.pose_error import pose_error
from jaco_hand_teleop.control.regulator_config import RegulatorConfig
from jaco_hand_teleop.control.teleop_status import TeleopState
from jaco_hand_teleop.control.velocity_ik import (decompose, manipulability, solve_velocity_ik, task_jacobian,
                                                  task_rank)
from jaco_hand_teleop.hand_observation import HandObservation

FULL_TASK_DOF = 6
STALL_PERIODS = 2.5      # [periods] a step later than this after the previous one: the loop stalled
ARM_LAG = 0.1            # [s] the measured velocity may trail the command by this much at the acceleration limit
NOTICEABLY_DAMPED = 0.9   # [1] status SINGULARITY when the damping keeps less than this part of the motion


@dataclass(frozen=True)
class RegulatorOutput:
    """One step's result; poses are 4x4 in the robot base frame, palm positions in the camera's optical frame."""

    joint_velocity: np.ndarray                  # [rad/s] arm joints in chain order
    gripper: Optional[float]                    # [0 open .. 1 closed], None = no command yet
    state: TeleopState
    message: str
    manipulability: float                       # [0..1] smallest over largest in-rank singular value of the task
    tool_pose: Optional[np.ndarray] = None      # current tool pose
    target_pose: Optional[np.ndarray] = None    # tracking target (tracking mode, engaged)
    palm: Optional[np.ndarray] = None           # filtered palm [m, camera frame]
    joystick_centre: Optional[np.ndarray] = None  # dead-zone sphere centre [m, camera frame] (joystick, engaged)
    input_age: float = float("nan")             # [s] since the last usable hand observation arrived (NaN = none)
    hand_latency: float = float("nan")          # [s] arrival - image stamp of the latest observation (NaN = none)


class _Effect:
    """What an input problem does to the engagement."""

    KEEP = "keep"    # a gap: slow down, stay engaged, resume with the next observation
    LOSE = "lose"    # a loss: disengage, resumable within reacquire_time
    DROP = "drop"    # implausible input: disengage, the next hand engages afresh


class Regulator:
    """Holds the regulator's internal state between :meth:`step` calls; :meth:`reset` returns to idle."""

    def __init__(self, chain, config: RegulatorConfig, keep_out: Optional[KeepOut] = None):
        self.chain, self.config = chain, config
        self.keep_out = keep_out   # Cartesian zones the command keeps the tool and wrist out of (None = none)
        self.period = 1.0 / config.rate_hz
        self.position_only = chain.dof < FULL_TASK_DOF
        self.mapping: Optional[CameraMapping] = None  # set by set_camera_pose (the node's tf lookup)
        self._camera_problem = "no camera pose yet"
        self.velocity_limits = np.asarray(chain.velocity_limits, float) * config.joint_velocity_fraction
        self.ik_settings = config.ik_settings()
        self.task_rank = task_rank(chain, self.position_only, config.orientation_length)
        self._svd = None   # this step's decomposition of the task Jacobian (velocity_ik.decompose)
        self.controller = make_controller(config.controller, config.p_gain, config.pi_k_i, config.pi_k_p)
        self.palm_filter = OneEuroFilter(config.filter_min_cutoff, config.filter_beta, config.filter_d_cutoff)
        # the palm's velocity for the feedforward: the filtered palm's rate of change, low-passed on its own (the
        # One Euro filter's own speed estimate is smoothed at filter_d_cutoff, too slow: a step would be overshot)
        self.palm_velocity = OneEuroFilter(config.feedforward_cutoff, 0.0, config.filter_d_cutoff)
        self.orientation_filter = OrientationSmoother(config.orientation_filter_min_cutoff,
                                                      config.orientation_filter_beta, config.filter_d_cutoff)
        self.hysteresis = OpenCloseHysteresis(config.gripper_switch_frames, config.min_confidence)
        self.engage = EngageStateMachine(config.engage_dwell, config.engage_still_radius, config.disengage_distance,
                                          config.reacquire_time)
        self.plausibility = HandPlausibility(config.plausibility_limits())
        self.timing = HandInputTiming(config.hand_period_range, config.hand_gap_periods, config.hand_lost_periods)
        self.reset()

    def reset(self) -> None:
        """Forget everything: idle, zero command, no gripper command."""
        self.command = np.zeros(self.chain.dof)
        self.gripper: Optional[float] = None
        self.manipulability = 0.0
        self._last_now: Optional[float] = None
        self._had_joint_state = False
        self._q: Optional[np.ndarray] = None   # [rad] this step's joint positions (None = unknown)
        self._q_missing_since: Optional[float] = None   # [s] since when the joint states are stale
        self._last_key = None                       # (stamp, received) of the latest observation taken
        self._verdict = None                        # what that observation was: see _take
        self._last_good_arrival: Optional[float] = None  # [s] local time the last usable observation arrived
        self._input_age = self._hand_latency = float("nan")
        self._measured: Optional[np.ndarray] = None  # [rad/s] this step's measured joint velocity
        self._resync = False                        # the next motion starts from the measured velocity
        self._palm: Optional[np.ndarray] = None
        self._palm_rotation: Optional[Rotation] = None
        self._tool_at_engage: Optional[np.ndarray] = None
        self._palm_rotation_at_engage: Optional[Rotation] = None
        self.engage.phase, self.engage.centre = EngagePhase.IDLE, None
        self.controller.reset()
        self.palm_filter.reset()
        self.palm_velocity.reset()
        self._palm_sample = None
        self.orientation_filter.reset()
        self.hysteresis.reset()
        self.plausibility.reset()
        self.timing.reset()

    def set_camera_pose(self, pose: Optional[np.ndarray], problem: str = "") -> None:
        """The camera's optical frame in the robot base frame (4x4, translation [m]), or None and why it is
        unknown: then a present hand is not followed and the arm stops."""
        self.mapping = None if pose is None else CameraMapping.from_pose(pose, self.config.motion_scale)
        self._camera_problem = problem or "camera pose unknown"

    # ------------------------------------------------------------------ step
    def step(self, q: Optional[np.ndarray], hand: Optional[HandObservation], now: float,
             joint_velocity: Optional[np.ndarray] = None) -> RegulatorOutput:
        """One control cycle at time ``now`` [s] with joint positions ``q`` [rad] (chain order; None = unknown),
        the latest hand observation (None = none received yet) and the arm's measured ``joint_velocity`` [rad/s]
        (chain order; None = unknown: then a restart ramps from the previous command)."""
        dt = self._advance_clock(now)
        self._take_measured_velocity(joint_velocity)
        self._q = None
        if q is None:
            if not self._had_joint_state:   # start-up: nothing has moved yet, nothing is wrong yet
                return self._stop(TeleopState.IDLE, "waiting for the first joint state", dt)
            if self._q_missing_since is None:
                self._q_missing_since = now
            if now - self._q_missing_since <= self.config.joint_state_lost_after:   # a gap: no state change
                return self._stop(self._phase_state(), "joint states late: slowing down", dt)
            return self._stop(TeleopState.ERROR, "joint states stopped arriving or are stale", dt)
        self._had_joint_state, self._q_missing_since = True, None
        q = np.asarray(q, float).ravel()
        if q.shape != (self.chain.dof,) or not np.all(np.isfinite(q)):
            return self._stop(TeleopState.ERROR, f"unusable joint state (need {self.chain.dof} finite values)", dt)
        self._q = q
        tool, jac = self.chain.pose_and_jacobian(q)
        self._svd = decompose(task_jacobian(jac, self.position_only, self.ik_settings.orientation_length))
        self.manipulability = manipulability(self._svd[1], self.task_rank)
        palm, problem, effect = self._read_hand(hand, now)
        if problem is not None:
            if effect == _Effect.DROP:
                self.engage.drop()
            elif effect == _Effect.LOSE:
                self.engage.update(None, now)
            return self._stop(problem[0], problem[1], dt, tool)
        if self.engage.update(palm, now):
            self._on_engage(tool)
        phase = self.engage.phase
        if phase == EngagePhase.ENGAGING:
            return self._stop(TeleopState.ENGAGING, "hold the hand still to engage", dt, tool)
        if phase != EngagePhase.ENGAGED:
            return self._stop(TeleopState.HAND_LOST, "hand moved beyond the clutch distance: hold still to "
                              "re-engage", dt, tool)
        self.gripper = self.config.gripper_open_value if self.hysteresis.is_open else self.config.gripper_closed_value
        if self.config.mode == "tracking":
            twist, target = self._tracking_twist(tool)
        else:
            twist, target = self._joystick_twist(tool), None
        if self._resync:   # after a stop or a stall: from what the arm does
            self.command = self._restart_velocity()
        self._resync = False
        # speeding up: no more than one period's worth per step, so late or bunched steps on a busy machine do
        # not add up to more than joint_acceleration_limit in wall time (stops use the full elapsed time)
        return self._move(q, jac, twist, min(dt, self.period), tool, target)

    # ------------------------------------------------------------- pieces
    def _advance_clock(self, now: float) -> float:
        """Time since the previous step [s]; the nominal period on the first step, when time went backwards and
        after a stall (more than ``STALL_PERIODS`` periods), after which the command restarts from the measured
        velocity: the arm's hardware watchdog may have stopped it meanwhile."""
        last, self._last_now = self._last_now, float(now)
        if last is None or not np.isfinite(now) or now <= last:
            return self.period
        if now - last > STALL_PERIODS * self.period:
            self._resync = True
            return self.period
        return now - last

    def _take_measured_velocity(self, joint_velocity: Optional[np.ndarray]) -> None:
        """Keep a usable measured velocity [rad/s]; an arm that does not follow the command (held, blocked, its
        watchdog stopped it) makes the next motion start from what it does."""
        measured = None if joint_velocity is None else np.asarray(joint_velocity, float).ravel()
        if measured is not None and (measured.shape != (self.chain.dof,) or not np.all(np.isfinite(measured))):
            measured = None
        self._measured = measured
        if measured is not None and \
                np.max(np.abs(self.command - measured)) > ARM_LAG * self.config.joint_acceleration_limit:
            self._resync = True

    def _read_hand(self, hand: Optional[HandObservation], now: float):
        """(filtered palm [m, camera frame], None, None) for usable input, else (None, (state, message), effect):
        a gap (input late or the hand briefly unseen while engaged) keeps the engagement and the state, a loss
        (no usable input for ``lost_after``) disengages, implausible input drops the engagement."""
        phase = self.engage.phase
        engaged_before = phase in (EngagePhase.ENGAGED, EngagePhase.LOST)
        absent_state = TeleopState.HAND_LOST if engaged_before else TeleopState.IDLE
        if hand is None:
            return None, (absent_state, "no hand observation received yet"), _Effect.LOSE
        if not hand.is_finite() or not np.isfinite(now):
            self._forget_hand()
            return None, (TeleopState.ERROR, "hand observation contains NaN or inf"), _Effect.DROP
        key = (hand.stamp, hand.received)
        if key != self._last_key:
            self._last_key, self._verdict = key, self._take(hand)
        verdict = self._verdict
        self._input_age = float("nan") if self._last_good_arrival is None else now - self._last_good_arrival
        age = np.inf if self._last_good_arrival is None else self._input_age
        if verdict is not None and verdict[1] == _Effect.DROP:
            self._forget_hand()
            return None, (TeleopState.ERROR, verdict[0]), _Effect.DROP
        if verdict is not None and phase == EngagePhase.ENGAGED and age <= self.timing.lost_after:
            return None, (self._mode_state(), f"{verdict[0]}: slowing down"), _Effect.KEEP
        if verdict is not None:
            self._forget_hand()
            return None, (absent_state, verdict[0]), _Effect.LOSE
        if age > self.timing.lost_after:
            self._forget_hand()
            period = self.timing.period
            return None, (absent_state, f"no hand input for {self.timing.lost_after * 1e3:.0f} ms "
                                        f"({self.timing.lost_periods:g} camera periods of {period * 1e3:.0f} ms)"), \
                _Effect.LOSE
        if self.mapping is None:
            self._forget_hand()
            return None, (TeleopState.ERROR, self._camera_problem), _Effect.LOSE
        if age > self.timing.gap_after or self._palm is None:
            return None, (self._phase_state(), "hand input late: slowing down"), _Effect.KEEP
        return self._palm, None, None

    def _take(self, hand: HandObservation):
        """Look at a new observation once: None when it is usable (the filters take it) or much later than usual
        (its image delayed in the pipeline: it counts as no new input), else (message, effect): no hand (LOSE) or
        refused (DROP)."""
        cfg = self.config
        arrival = hand.stamp if hand.received is None else hand.received
        self._hand_latency = arrival - hand.stamp
        if abs(self._hand_latency) > cfg.hand_stamp_tolerance:
            return (f"hand observation stamp {-self._hand_latency * 1e3:+.0f} ms off its arrival time (tolerance "
                    f"{cfg.hand_stamp_tolerance * 1e3:.0f} ms: clocks not synchronised?): observation refused",
                    _Effect.DROP)
        if self.timing.arrived(arrival, hand.stamp) > self.timing.lost_after:
            return None
        if not hand.present or hand.confidence < cfg.min_confidence:
            return ("no hand in view" if not hand.present else
                    f"hand confidence {hand.confidence:.2f} below {cfg.min_confidence:.2f}", _Effect.LOSE)
        refusal = self.plausibility.refusal(hand)
        if refusal is not None:
            return refusal, _Effect.DROP
        self._last_good_arrival = arrival
        self._palm = self.palm_filter(hand.position, hand.stamp)
        if self._palm_sample is not None and hand.stamp > self._palm_sample[1]:
            previous, stamp = self._palm_sample
            self.palm_velocity((self._palm - previous) / (hand.stamp - stamp), hand.stamp)
        self._palm_sample = (self._palm.copy(), hand.stamp)
        if hand.orientation_confidence >= cfg.orientation_min_confidence:
            self._palm_rotation = self.orientation_filter(hand.orientation, hand.stamp)
        self.hysteresis.update(hand.is_open, hand.open_confidence)
        return None

    def _mode_state(self) -> TeleopState:
        """The state of an engaged regulator moving normally."""
        return TeleopState.TRACKING if self.config.mode == "tracking" else TeleopState.JOYSTICK

    def _phase_state(self) -> TeleopState:
        """The state that says where the engagement is (kept through a gap in the input)."""
        return {EngagePhase.ENGAGED: self._mode_state(), EngagePhase.ENGAGING: TeleopState.ENGAGING,
                EngagePhase.LOST: TeleopState.HAND_LOST}.get(self.engage.phase, TeleopState.IDLE)

    def _forget_hand(self) -> None:
        """Drop the filters' history, so the next engage starts from fresh observations."""
        self._palm, self._palm_rotation = None, None
        self.palm_filter.reset()
        self.palm_velocity.reset()
        self._palm_sample = None
        self.orientation_filter.reset()

    def _on_engage(self, tool: np.ndarray) -> None:
        """Identify the palm pose now with the tool pose now (thesis 2.1) and start the controller afresh."""
        self._tool_at_engage = tool.copy()
        self._palm_rotation_at_engage = self._palm_rotation
        self.controller.reset()

    def _target_rotation(self) -> np.ndarray:
        """Tool orientation target: the engage orientation, turned by the palm's rotation since engage when
        orientation tracking is on and the palm orientation is known."""
        held = self._tool_at_engage[:3, :3]
        if not self.config.track_orientation or self._palm_rotation is None \
                or self._palm_rotation_at_engage is None:
            return held
        change = (self._palm_rotation * self._palm_rotation_at_engage.inv()).as_matrix()
        return self.mapping.rotation_change(change) @ held

    def _tracking_twist(self, tool: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        """Controller output for e = t − w, as a twist [m/s, rad/s] (3-vector for the position-only task)."""
        target = np.eye(4)
        target[:3, 3] = self._tool_at_engage[:3, 3] + self.mapping.displacement(self._palm - self.engage.centre)
        target[:3, :3] = self._target_rotation()
        error = pose_error(target, tool)
        if self.position_only:
            error = error[:3]
        twist = self.controller.update(error) / self.period
        if self.config.feedforward:
            twist[:3] = self._with_feedforward(twist[:3], error[:3])
        return twist, target

    def _with_feedforward(self, linear: np.ndarray, error: np.ndarray) -> np.ndarray:
        """``linear`` [m/s] plus the palm's filtered velocity mapped to the tool. Along the position ``error`` [m]
        the feedforward counts only while it points towards the target, and the sum never carries the tool past
        the target within one step: a moving hand is followed without the P loop's lag, a step is not
        overshot."""
        velocity = self.palm_velocity.value
        if velocity is None:
            return linear
        feedforward = self.mapping.displacement(velocity)
        distance = float(np.sqrt(error @ error))
        if distance < 1e-9:
            return linear
        towards = error / distance
        along = float(feedforward @ towards)
        total = linear + feedforward - min(along, 0.0) * towards
        ahead = float(total @ towards)
        if ahead * self.period > distance:
            total = total - (ahead - distance / self.period) * towards
        return total

    def _joystick_twist(self, tool: np.ndarray) -> np.ndarray:
        """Linear velocity from the palm's offset off the sphere centre; orientation held (P, ``p_gain``)."""
        cfg = self.config
        offset = self.mapping.rotation @ (self._palm - self.engage.centre)
        linear = joystick_velocity(offset, cfg.joystick_radius, cfg.joystick_ramp, cfg.joystick_max_speed)
        if self.position_only:
            return linear
        target = tool.copy()
        target[:3, :3] = self._tool_at_engage[:3, :3]
        return np.concatenate([linear, cfg.p_gain / self.period * pose_error(target, tool)[3:]])

    def _move(self, q: np.ndarray, jac: np.ndarray, twist: np.ndarray, dt: float, tool: np.ndarray,
              target: Optional[np.ndarray]) -> RegulatorOutput:
        """Cap the twist, solve the velocity IK within the joint bounds, then make the command that is sent
        satisfy every limit (acceleration, joint speed, stopping distance to the joint limits, tool speed caps);
        status from what limited the motion."""
        cfg = self.config
        linear, linear_scale = cap_speed(twist[:3], cfg.tool_speed_cap)
        scale = linear_scale
        if twist.size == 6:
            angular, angular_scale = cap_speed(twist[3:], cfg.tool_angular_speed_cap)
            scale = min(linear_scale, angular_scale)
            twist = twist * scale  # one factor for both parts: the direction is kept
        else:
            twist = linear
        chain, accel = self.chain, cfg.joint_acceleration_limit
        lowest, highest = stopping_bounds(q, chain.lower, chain.upper, cfg.joint_limit_margin, accel, self.period)
        ik = solve_velocity_ik(jac, q, twist, chain.lower, chain.upper, lowest, highest, self.velocity_limits,
                               self.ik_settings, self.task_rank, self._svd)
        lowest, highest = np.maximum(lowest, -self.velocity_limits), np.minimum(highest, self.velocity_limits)
        self.command, cap_scale = limit_command(ik.joint_velocity, self.command, lowest, highest, accel, dt, jac[:3],
                                                cfg.tool_speed_cap, jac[3:], cfg.tool_angular_speed_cap)
        keep_out = self._keep_out(lowest, highest)
        self.controller.saturated(scale * ik.followed * ik.velocity_scale * cap_scale)
        mode_state = TeleopState.TRACKING if cfg.mode == "tracking" else TeleopState.JOYSTICK
        if ik.blocked_joints:   # first: a held joint is what to act on (and it can cause the damping too)
            names = ", ".join(chain.joint_names[i] for i in ik.blocked_joints)
            state, message = TeleopState.JOINT_LIMIT, f"held at the limit margin: {names}"
        elif keep_out:
            state, message = mode_state, f"keep-out: {keep_out}"
        elif ik.followed < NOTICEABLY_DAMPED:
            state, message = TeleopState.SINGULARITY, f"damped near a singularity ({100 * ik.followed:.0f} % of " \
                                                      "the motion followed)"
        else:
            state, message = mode_state, cfg.mode
        return self._output(state, message, tool, target)

    def _stop(self, state: TeleopState, message: str, dt: float,
              tool: Optional[np.ndarray] = None) -> RegulatorOutput:
        """Decelerate every joint in proportion to zero at ``stop_deceleration`` from the restart velocity (an arm
        its watchdog already slowed is not sped up again); the next motion starts from the restart velocity."""
        cfg, chain = self.config, self.chain
        self.command = limit_acceleration(np.zeros(chain.dof), self._restart_velocity(), cfg.stop_deceleration, dt)
        if self._q is not None:   # a slow joint near its limit must not coast while a fast one brakes: each joint
            # also within the speed from which it still stops before its margin at stop_deceleration
            lowest, highest = stopping_bounds(self._q, chain.lower, chain.upper, cfg.joint_limit_margin,
                                              cfg.stop_deceleration, self.period)
            self.command = np.minimum(np.maximum(self.command, lowest), highest)
        self._keep_out(-np.abs(self.command), np.abs(self.command))   # braking, no joint speeds up
        self._resync = True
        return self._output(state, message, tool, None)

    def _keep_out(self, lowest: np.ndarray, highest: np.ndarray) -> str:
        """Reduce the command so the tool and wrist points stay out of the keep-out zones, within [``lowest``,
        ``highest``] [rad/s]; what limited it ("" = nothing, or no zones, or the joint state unknown)."""
        if self.keep_out is None or self._q is None:
            return ""
        self.command, reason = self.keep_out.limit(self._q, self.command, self.period, lowest, highest)
        return reason

    def _restart_velocity(self) -> np.ndarray:
        """[rad/s] per joint the previous command or the measured velocity, whichever is nearer zero (0 when
        they disagree in sign): a stalled or held arm restarts from rest, a measurement older than the last
        deceleration does not speed it up again."""
        if self._measured is None:
            return self.command.copy()
        nearer = np.sign(self.command) * np.minimum(np.abs(self.command), np.abs(self._measured))
        return np.where(self.command * self._measured > 0.0, nearer, 0.0)

    def _output(self, state: TeleopState, message: str, tool: Optional[np.ndarray],
                target: Optional[np.ndarray]) -> RegulatorOutput:
        if not np.all(np.isfinite(self.command)):
            self.command = np.zeros(self.chain.dof)
            state, message = TeleopState.ERROR, "non-finite command replaced by zero"
        engaged = self.engage.phase == EngagePhase.ENGAGED
        centre = self.engage.centre if engaged and self.config.mode == "joystick" else None
        return RegulatorOutput(self.command.copy(), self.gripper, state, message, self.manipulability, tool, target,
                               None if self._palm is None else self._palm.copy(), centre, self._input_age,
                               self._hand_latency)
