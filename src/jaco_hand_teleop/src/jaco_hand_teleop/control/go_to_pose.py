"""Go to a pose: the global IK's joint solution reached along a straight joint-space line with a trapezoidal speed
profile, every joint within its velocity limit (times a fraction) and the acceleration limit, inside the joint
limits all the way (the limits are a box, the line between two points inside it stays inside). Pure."""
from dataclasses import dataclass
from typing import List, Tuple

import numpy as np

from jaco_hand_teleop.control.global_ik import GlobalIkResult, GlobalIkSettings, solve_global_ik
from jaco_hand_teleop.errors import TeleopError

SAMPLE_PERIOD = 0.05   # [s] between the trajectory points sent for the profile
STILL = 1e-9           # [rad | m] a joint change below this is no motion


class GoToPoseError(TeleopError):
    """The pose cannot be reached (the message says why)."""


@dataclass(frozen=True)
class JointMove:
    """A planned move: ``points`` are (time from start [s], joint positions [rad | m]) ending at ``goal``."""

    goal: np.ndarray
    duration: float                       # [s]
    points: List[Tuple[float, np.ndarray]]
    ik: GlobalIkResult


def trapezoid_duration(distance: float, speed: float, acceleration: float) -> float:
    """[s] to cover ``distance`` from rest to rest at most at ``speed`` and ``acceleration``."""
    if distance <= 0.0:
        return 0.0
    if distance >= speed * speed / acceleration:      # reaches the top speed
        return distance / speed + speed / acceleration
    return 2.0 * float(np.sqrt(distance / acceleration))  # triangle


def trapezoid_progress(t: float, duration: float, distance: float, acceleration: float) -> float:
    """Fraction [0..1] of the way covered at ``t`` [s] by the fastest rest-to-rest trapezoid of ``duration`` for
    ``distance`` with ``acceleration`` (the one the slowest joint needs; the others follow it in proportion)."""
    if duration <= 0.0 or distance <= 0.0:
        return 1.0
    t = min(max(t, 0.0), duration)
    # ramp time r from distance = a r (duration - r): the smaller root
    disc = max(duration * duration - 4.0 * distance / acceleration, 0.0)
    ramp = 0.5 * (duration - float(np.sqrt(disc)))
    top = acceleration * ramp
    if t < ramp:
        covered = 0.5 * acceleration * t * t
    elif t <= duration - ramp:
        covered = 0.5 * acceleration * ramp * ramp + top * (t - ramp)
    else:
        left = duration - t
        covered = distance - 0.5 * acceleration * left * left
    return min(max(covered / distance, 0.0), 1.0)


def plan_go_to_pose(chain, q: np.ndarray, target: np.ndarray, speed_fraction: float, acceleration: float,
                    settings: GlobalIkSettings, rng: np.random.Generator, **solver_options) -> JointMove:
    """The move from ``q`` [rad] to joints that put the tool at the 4x4 ``target`` (base frame), each joint at most
    at ``speed_fraction`` of its velocity limit and ``acceleration`` [rad/s^2]. Raises GoToPoseError."""
    if not 0.0 < speed_fraction <= 1.0:
        raise GoToPoseError(f"speed fraction must be in (0, 1], got {speed_fraction}")
    target = np.asarray(target, float)
    if target.shape != (4, 4) or not np.all(np.isfinite(target)):
        raise GoToPoseError("target pose must be a finite 4x4 transform")
    rotation = target[:3, :3]
    if not np.allclose(rotation @ rotation.T, np.eye(3), atol=1e-6):
        raise GoToPoseError("target orientation is not a rotation (normalise the quaternion)")
    q = np.asarray(q, float)
    ik = solve_global_ik(chain, target, q, settings, rng, **solver_options)
    if not ik.converged:
        raise GoToPoseError(f"no joint solution within the limits found in {ik.elapsed * 1e3:.0f} ms "
                            f"({ik.attempts} attempts): best {ik.position_error * 1e3:.1f} mm, "
                            f"{np.degrees(ik.orientation_error):.1f} deg away")
    delta = ik.q - q
    moving = np.abs(delta) > STILL   # (wrapping continuous joints leaves round-off)
    if not moving.any():
        return JointMove(ik.q, 0.0, [], ik)
    speeds = np.asarray(chain.velocity_limits, float) * speed_fraction
    speeds = np.where(np.isfinite(speeds), speeds, 1.0)   # [rad/s] a joint without a limit: 1 rad/s (a choice)
    # one profile for the path parameter s in [0, 1] (q = q0 + s·delta): its speed and acceleration bounded so
    # that every joint stays within its own limits
    path_speed = float(np.min(speeds[moving] / np.abs(delta[moving])))
    path_acceleration = float(acceleration / np.max(np.abs(delta[moving])))
    duration = trapezoid_duration(1.0, path_speed, path_acceleration)
    count = max(int(np.ceil(duration / SAMPLE_PERIOD)), 1)
    times = np.linspace(duration / count, duration, count)
    points = [(float(t), q + trapezoid_progress(t, duration, 1.0, path_acceleration) * delta) for t in times]
    return JointMove(ik.q, duration, points, ik)
