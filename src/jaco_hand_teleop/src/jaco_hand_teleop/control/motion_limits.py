"""Limits applied to a joint velocity command: velocity scaling that keeps the direction, joint position margins
that stop only outward motion, a tool linear speed cap and an acceleration limit."""
import numpy as np


def scale_to_velocity_limits(qdot: np.ndarray, limits: np.ndarray):
    """(qdot scaled as a whole so that |qdot_i| <= limits_i [rad/s], the scale factor [0..1])."""
    qdot = np.asarray(qdot, float)
    ratio = np.abs(qdot) / np.asarray(limits, float)
    worst = float(np.max(ratio)) if ratio.size else 0.0
    if worst <= 1.0:
        return qdot, 1.0
    return qdot / worst, 1.0 / worst


def outward_at_margin(q: np.ndarray, qdot: np.ndarray, lower: np.ndarray, upper: np.ndarray,
                      margin: float) -> np.ndarray:
    """Mask of joints within ``margin`` [rad] of a limit whose velocity points further out (infinite limits never)."""
    q, qdot = np.asarray(q, float), np.asarray(qdot, float)
    return ((q >= upper - margin) & (qdot > 0.0)) | ((q <= lower + margin) & (qdot < 0.0))


def cap_speed(velocity: np.ndarray, cap: float):
    """(``velocity`` scaled so its norm is at most ``cap``, the scale factor [0..1])."""
    velocity = np.asarray(velocity, float)
    speed = float(np.linalg.norm(velocity))
    if speed <= cap:
        return velocity, 1.0
    return velocity * (cap / speed), cap / speed


def limit_acceleration(qdot: np.ndarray, previous: np.ndarray, max_acceleration: float, dt: float) -> np.ndarray:
    """``qdot`` reached from ``previous`` with no joint changing faster than ``max_acceleration`` [rad/s²] over
    ``dt`` [s]; the change is scaled as a whole, so a stop decelerates every joint in proportion."""
    qdot, previous = np.asarray(qdot, float), np.asarray(previous, float)
    change = qdot - previous
    worst = float(np.max(np.abs(change))) if change.size else 0.0
    allowed = max_acceleration * dt
    if worst <= allowed:
        return qdot
    return previous + change * (allowed / worst)
