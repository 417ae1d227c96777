"""A joint-space position goal followed over time: piecewise-linear through the trajectory's points (pure)."""
from typing import Sequence, Tuple

import numpy as np

from jaco_hw_interface.robot_hw import CommandError
from jaco_hw_interface.robot_limits import JointLimits

SPEED_TOLERANCE = 1e-6  # [-] relative: a segment planned at exactly the velocity limit is not refused


class JointTrajectoryPlan:
    """Positions [rad | m] over time, starting at ``start_position`` at ``start_time`` [s] and passing through
    ``points`` = (time_from_start [s], positions) pairs, strictly increasing in time."""

    def __init__(self, start_time: float, start_position: Sequence[float],
                 points: Sequence[Tuple[float, Sequence[float]]]):
        start = np.asarray(start_position, float)
        times = [0.0] + [float(t) for t, _ in points]
        positions = [start] + [np.asarray(p, float) for _, p in points]
        if not points:
            raise CommandError("trajectory has no points")
        for i, p in enumerate(positions[1:]):
            if p.shape != start.shape or not np.all(np.isfinite(p)):
                raise CommandError(f"trajectory point {i}: expected {start.size} finite positions, got {p.tolist()}")
        if not np.all(np.isfinite(times)) or np.any(np.diff(times) <= 0):
            raise CommandError("trajectory time_from_start must be finite and strictly increasing from > 0 s, got "
                                + ", ".join(f"{t:g}" for t in times[1:]))
        self.start_time = float(start_time)
        self._times = np.array(times)
        self._positions = np.stack(positions)

    @property
    def end_time(self) -> float:
        """[s] when the last point is reached."""
        return self.start_time + float(self._times[-1])

    @property
    def goal(self) -> np.ndarray:
        """The last point's positions."""
        return self._positions[-1].copy()

    def require_within(self, limits: JointLimits) -> None:
        """Raise CommandError naming the joint, its limit and the value when a point is outside the position limits
        or a segment (the first from the start position) needs more than a joint's velocity limit [rad/s]."""
        for i, p in enumerate(self._positions[1:]):
            outside = limits.outside(p)
            if outside:
                raise CommandError(f"trajectory point {i} refused: {outside} (the joint's limits)")
        speeds = np.abs(np.diff(self._positions, axis=0)) / np.diff(self._times)[:, None]
        excess = speeds / limits.velocity
        segment, joint = np.unravel_index(int(np.argmax(excess)), excess.shape)
        if excess[segment, joint] > 1.0 + SPEED_TOLERANCE:
            raise CommandError(f"trajectory refused: reaching point {segment} needs "
                               f"{speeds[segment, joint]:.4g} rad/s on {limits.names[joint]}, its velocity limit is "
                               f"{limits.velocity[joint]:g} rad/s")

    def done(self, time: float) -> bool:
        return time >= self.end_time

    def sample(self, time: float) -> np.ndarray:
        """Positions at ``time`` [s] (the start before it, the goal after the end)."""
        t = float(time) - self.start_time
        return np.array([np.interp(t, self._times, self._positions[:, j]) for j in range(self._positions.shape[1])])


def homing_plan(time: float, position: Sequence[float], home: Sequence[float], velocity_limits: Sequence[float],
                continuous: Sequence[bool], speed_fraction: float) -> JointTrajectoryPlan:
    """A straight joint-space move from ``position`` to ``home`` [rad] lasting as long as the slowest joint needs at
    ``speed_fraction`` (0..1] of its velocity limit [rad/s]. Continuous joints take the shorter way round."""
    q = np.asarray(position, float)
    delta = np.asarray(home, float) - q
    wrap = np.asarray(continuous, bool)
    delta[wrap] = (delta[wrap] + np.pi) % (2 * np.pi) - np.pi
    speed = np.asarray(velocity_limits, float) * float(speed_fraction)
    duration = max(float(np.max(np.abs(delta) / speed)), 1e-3)
    return JointTrajectoryPlan(time, q, [(duration, q + delta)])
