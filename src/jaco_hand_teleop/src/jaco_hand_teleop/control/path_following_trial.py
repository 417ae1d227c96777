"""Closed-loop teleoperation trial on any arm: a random continuous reachable tool path (a smooth joint-space walk
inside the limits, so every pose on it is reachable), played as hand observations at the camera rate into the
:class:`~jaco_hand_teleop.control.regulator.Regulator`, with a perfect actuator (q += command·dt). Counts every
step that breaks a limit on the command that was sent, and whether the tool ends at the path's end.
Pure: no rospy; used by the unit tests and bench/bench_regulator_paths.py."""
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.config_loading import load_config
from jaco_hand_teleop.control.pose_error import pose_error
from jaco_hand_teleop.control.regulator import Regulator
from jaco_hand_teleop.control.regulator_config import RegulatorConfig
from jaco_hand_teleop.hand_observation import HandObservation

CAMERA_POSE = np.array([[0.0, 0.0, 1.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.0, -1.0, 0.0, 0.4], [0.0, 0.0, 0.0, 1.0]])
PALM_START = np.array([0.0, 0.0, 1.5])   # [m, optical frame]


@dataclass(frozen=True)
class JointWalk:
    """Waypoints [rad] joined by cosine blends (zero velocity at each waypoint), ``durations`` [s] per segment."""

    waypoints: np.ndarray
    durations: np.ndarray

    @property
    def duration(self) -> float:
        return float(np.sum(self.durations))

    def __call__(self, t: float) -> np.ndarray:
        """Joint vector [rad] at ``t`` [s] after the start (held at the ends)."""
        ends = np.cumsum(self.durations)
        k = int(np.searchsorted(ends, t))
        if k >= self.durations.size:
            return self.waypoints[-1].copy()
        s = (t - (ends[k] - self.durations[k])) / self.durations[k]
        blend = 0.5 - 0.5 * np.cos(np.pi * min(max(s, 0.0), 1.0))
        return self.waypoints[k] + blend * (self.waypoints[k + 1] - self.waypoints[k])


def random_joint_walk(chain, rng: np.random.Generator, segments: int = 3, step: float = 0.6,
                      tool_speed: float = 0.15, tool_angular_speed: float = 0.5, joint_speed_fraction: float = 0.5,
                      inset: float = 0.1) -> JointWalk:
    """A walk through ``segments`` random joint-space steps of up to ``step`` [rad] per joint, inside the limits
    shrunk by ``inset`` of each range (continuous joints: within [-pi, pi]); each segment slow enough that the tool
    stays under ``tool_speed`` [m/s] and ``tool_angular_speed`` [rad/s] and joints under ``joint_speed_fraction``
    of their velocity limits (peak speed of a cosine blend: pi/2 times the mean)."""
    lower = np.where(np.isfinite(chain.lower), chain.lower, -np.pi)
    upper = np.where(np.isfinite(chain.upper), chain.upper, np.pi)
    span = upper - lower
    lower, upper = lower + inset * span, upper - inset * span
    points = [rng.uniform(lower, upper)]
    for _ in range(segments):
        points.append(np.clip(points[-1] + rng.uniform(-step, step, chain.dof), lower, upper))
    durations = []
    for a, b in zip(points, points[1:]):
        poses = [chain.fk(a + s * (b - a)) for s in np.linspace(0.0, 1.0, 41)]
        linear = max(np.linalg.norm(q1[:3, 3] - q0[:3, 3]) for q0, q1 in zip(poses, poses[1:])) * 40
        angular = max(np.linalg.norm(pose_error(q1, q0)[3:]) for q0, q1 in zip(poses, poses[1:])) * 40
        joint = float(np.max(np.abs(b - a) / (joint_speed_fraction * chain.velocity_limits)))
        # per unit of the blend parameter; the blend's peak rate is pi/2 per segment duration
        durations.append(max(0.5 * np.pi * max(linear / tool_speed, angular / tool_angular_speed, joint), 0.2))
    return JointWalk(np.array(points), np.array(durations))


def trial_config(chain, **overrides) -> RegulatorConfig:
    """The default regulator config for a trial on ``chain``: orientation followed on 6-D tasks, the palm moving
    half the tool's displacement (long paths stay in view), no clutch distance (a long path is not a hand leaving)."""
    values = {"track_orientation": chain.dof >= 6, "motion_scale": 2.0, "disengage_distance": 0.0}
    values.update(overrides)
    return load_config(RegulatorConfig, values)


@dataclass(frozen=True)
class TrialResult:
    """What one trial measured, on the command sent at every step."""

    steps: int
    over_tool_speed: int            # steps with |J_v·qdot| above the cap
    over_tool_angular_speed: int    # steps with |J_w·qdot| above its cap (6-D task only)
    over_joint_speed: int           # steps with some |qdot_i| above its limit
    limit_excursions: int           # steps with some joint beyond its limit margin
    non_finite: int                 # steps with NaN or inf in the command
    end_position_error: float       # [m] tool to the path's end after settling
    end_orientation_error: float    # [rad] (6-D task only, else 0)
    max_tool_speed: float           # [m/s]
    tracking_errors: np.ndarray = None  # [m] per step while the path runs: tool to the path's pose at that time

    def followed(self, position_tolerance: float = 0.005, orientation_tolerance: float = 0.05) -> bool:
        """The tool ended within the tolerances [m, rad] of the path's end."""
        return self.end_position_error <= position_tolerance and self.end_orientation_error <= orientation_tolerance


def run_trial(chain, config, walk: JointWalk, rate_hz: float = 100.0, camera_hz: float = 30.0,
              engage_time: float = 0.8, settle_time: float = 2.0) -> TrialResult:
    """Engage with the hand still at the walk's start pose, follow the walk's tool path from the camera samples,
    hold its end for ``settle_time`` [s]; the arm starts at the walk's first joint vector."""
    reg = Regulator(chain, config)
    reg.set_camera_pose(CAMERA_POSE)
    full_task = chain.dof >= 6
    camera = CAMERA_POSE[:3, :3]
    start_tool = chain.fk(walk(0.0))
    q = walk(0.0)
    dt = 1.0 / rate_hz
    margin, tolerance = config.joint_limit_margin, 1e-9
    limits = np.asarray(chain.velocity_limits, float) * config.joint_velocity_fraction
    counts = np.zeros(5, int)
    max_speed = 0.0
    tracking = []
    steps = int(round((engage_time + walk.duration + settle_time) * rate_hz))
    for i in range(steps):
        now = i * dt
        stamp = np.floor(now * camera_hz) / camera_hz
        target = chain.fk(walk(max(stamp - engage_time, 0.0)))
        palm = PALM_START + camera.T @ (target[:3, 3] - start_tool[:3, 3]) / config.motion_scale
        palm_rotation = camera.T @ target[:3, :3] @ start_tool[:3, :3].T @ camera
        hand = HandObservation(stamp=stamp, present=True, position=palm,
                               orientation=Rotation.from_matrix(palm_rotation).as_quat(),
                               orientation_confidence=1.0 if full_task else 0.0, confidence=1.0, open_confidence=1.0)
        jac = chain.jacobian(q)
        command = reg.step(q, hand, now).joint_velocity
        if not np.all(np.isfinite(command)):
            counts[4] += 1
            continue
        speed = float(np.linalg.norm(jac[:3] @ command))
        max_speed = max(max_speed, speed)
        counts[0] += speed > config.tool_speed_cap + tolerance
        counts[1] += full_task and np.linalg.norm(jac[3:] @ command) > config.tool_angular_speed_cap + tolerance
        counts[2] += bool(np.any(np.abs(command) > limits + tolerance))
        if engage_time < now <= engage_time + walk.duration:   # the tool against where the path is now
            tracking.append(float(np.linalg.norm(chain.fk(q)[:3, 3] - chain.fk(walk(now - engage_time))[:3, 3])))
        q = q + command * dt
        counts[3] += bool(np.any(q > chain.upper - margin + tolerance) or np.any(q < chain.lower + margin - tolerance))
    error = pose_error(chain.fk(walk(walk.duration)), chain.fk(q))
    return TrialResult(steps, int(counts[0]), int(counts[1]), int(counts[2]), int(counts[3]), int(counts[4]),
                       float(np.linalg.norm(error[:3])), float(np.linalg.norm(error[3:])) if full_task else 0.0,
                       max_speed, np.array(tracking))
