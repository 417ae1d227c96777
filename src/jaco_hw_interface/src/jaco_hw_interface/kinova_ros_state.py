"""The pure parts of the kinova_ros backend: kinova-ros's names and units, its 10 Hz joint states turned into a
100 Hz estimate, and when to send a finger goal (no rospy; times [s] are passed in).

kinova-ros conventions (kinova_driver/src/kinova_arm.cpp): the driver node is ``<prefix>_driver``; it publishes
``out/joint_state`` every ``status_interval_seconds`` (0.1 s) with joints ``<prefix>_joint_1..n`` [rad, raw actuator
angles], ``<prefix>_joint_finger_1..3`` [rad = ticks * 80/6800 deg] and ``<prefix>_joint_finger_tip_1..3`` (always 0);
it takes ``in/joint_velocity`` (kinova_msgs/JointVelocity, joint1..joint7 [deg/s], each message one 10 ms point of
the arm's stream, so it must be repeated at 100 Hz)."""
import math
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

MAX_ACTUATORS = 7  # fields joint1..joint7 of kinova_msgs/JointVelocity


def driver_joint_names(prefix: str, arm: int, fingers: int) -> Tuple[List[str], List[str]]:
    """The driver's names of our arm joints (in order) and of our fingers: ``<prefix>_joint_<i>`` and
    ``<prefix>_joint_finger_<i>``, i from 1."""
    return ([f"{prefix}_joint_{i + 1}" for i in range(arm)],
            [f"{prefix}_joint_finger_{i + 1}" for i in range(fingers)])


def joint_velocity_fields(velocity: Sequence[float]) -> Dict[str, float]:
    """kinova_msgs/JointVelocity fields joint1..joint7 [deg/s] for arm joint velocities [rad/s] (unused actuators
    0). ValueError beyond 7 joints."""
    v = np.degrees(np.asarray(velocity, float))
    if v.size > MAX_ACTUATORS:
        raise ValueError(f"kinova_msgs/JointVelocity carries {MAX_ACTUATORS} joints, the arm has {v.size}")
    return {f"joint{i + 1}": float(v[i]) if i < v.size else 0.0 for i in range(MAX_ACTUATORS)}


def select_joints(names: Sequence[str], values: Sequence[float], wanted: Sequence[str], what: str) -> np.ndarray:
    """``values`` of the ``wanted`` names, in that order, from a JointState's ``names``/``values``. ValueError naming
    the missing joints and the ones the message has."""
    index = {name: i for i, name in enumerate(names)}
    missing = [name for name in wanted if name not in index]
    if missing or len(values) < len(names):
        raise ValueError(f"{what} lacks {', '.join(missing) or 'values'}; it has: {', '.join(names) or 'no joints'}")
    return np.array([values[index[name]] for name in wanted], float)


@dataclass(frozen=True)
class DriverSample:
    """One driver joint state: when it was measured and arrived [s], arm joints [rad] (raw), fingers [rad] (driver's
    scale), arm efforts [N m]."""

    stamp: float
    arrival: float
    arm: np.ndarray
    fingers: np.ndarray
    effort: np.ndarray

    def measured_at(self, max_offset: float) -> float:
        """[s] the header stamp, unless it is zero or more than ``max_offset`` [s] from the arrival (a clock of
        another host): then the arrival."""
        if self.stamp <= 0.0 or abs(self.arrival - self.stamp) > max_offset:
            return self.arrival
        return self.stamp


class DeadReckoning:
    """Positions between two driver samples: the last measured positions advanced by the velocity points sent
    since, for at most ``horizon`` [s] past the measurement, so the 100 Hz /joint_states follow the arm between its
    10 Hz samples instead of stepping. Like the arm's trajectory FIFO, each point drives the arm for
    ``point_duration`` [s] from when it is sent or, when the points before it are still running, after them."""

    def __init__(self, horizon: float, point_duration: float):
        self.horizon, self.point = float(horizon), float(point_duration)
        self.time = -math.inf                     # [s] of the measurement
        self.position: Optional[np.ndarray] = None  # [rad] measured
        self.points: List[Tuple[float, np.ndarray]] = []  # (start [s], velocity [rad/s]), in order

    def measured(self, time: float, position: Sequence[float]) -> None:
        """A new measurement at ``time`` [s]: the points that ended before it are in it."""
        self.time, self.position = float(time), np.array(position, float)
        self.points = [(start, v) for start, v in self.points if start + self.point > self.time]

    def sent(self, time: float, velocity: Sequence[float]) -> None:
        """The velocity point [rad/s] written at ``time`` [s]."""
        start = max(float(time), self.points[-1][0] + self.point) if self.points else float(time)
        self.points.append((start, np.array(velocity, float)))

    def velocity(self, time: float) -> np.ndarray:
        """[rad/s] of the newest point started by ``time`` [s]; zero when it ended more than a point's duration
        before (the stream has stopped)."""
        started = [(start, v) for start, v in self.points if start <= time]
        if not started or started[-1][0] + 2.0 * self.point < time:
            return np.zeros_like(self.position)
        return started[-1][1].copy()

    def estimate(self, time: float) -> np.ndarray:
        """[rad] the position at ``time`` [s] (>= the measurement's time)."""
        end = min(float(time), self.time + self.horizon)
        q = self.position.copy()
        for start, v in self.points:
            overlap = min(start + self.point, end) - max(start, self.time)
            if overlap > 0:
                q += v * overlap
        return q


class FingerGoalPolicy:
    """When to send kinova-ros a finger goal. Each goal makes its driver erase the arm's queued points and hold the
    arm while the fingers move, and a goal sent during another preempts it (the driver restarts its API), so goals
    go out only for a change of at least ``step`` [closure 0..1] and at least ``interval`` [s] apart."""

    def __init__(self, step: float, interval: float, closure: float):
        """``closure`` [0..1]: where the fingers are at start (no goal is sent for it)."""
        self.step, self.interval = float(step), float(interval)
        self.sent_closure = float(closure)
        self.sent_time = -math.inf
        self.goals = 0

    def due(self, closure: float, time: float) -> bool:
        """True (and counted as sent) when a goal for ``closure`` should go out at ``time`` [s]."""
        if abs(closure - self.sent_closure) < self.step or time - self.sent_time < self.interval:
            return False
        self.sent_closure, self.sent_time = float(closure), float(time)
        self.goals += 1
        return True
