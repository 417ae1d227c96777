"""Limits applied to a joint velocity command: velocity scaling that keeps the direction, joint position bounds
that shrink with speed (a joint can always stop before its limit margin at the acceleration limit), tool speed caps,
an acceleration limit, and :func:`limit_command`, which makes the command that is sent satisfy all of them."""
import numpy as np


def scale_to_velocity_limits(qdot: np.ndarray, limits: np.ndarray):
    """(qdot scaled as a whole so that |qdot_i| <= limits_i [rad/s], the scale factor [0..1])."""
    qdot = np.asarray(qdot, float)
    ratio = np.abs(qdot) / np.asarray(limits, float)
    worst = float(np.max(ratio)) if ratio.size else 0.0
    if worst <= 1.0:
        return qdot, 1.0
    return qdot / worst, 1.0 / worst


def cap_speed(velocity: np.ndarray, cap: float):
    """(``velocity`` scaled so its norm is at most ``cap``, the scale factor [0..1])."""
    velocity = np.asarray(velocity, float)
    speed = float(np.sqrt(velocity @ velocity))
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


def stopping_bounds(q: np.ndarray, lower: np.ndarray, upper: np.ndarray, margin: float, max_acceleration: float,
                    period: float):
    """(lowest, highest) joint velocity [rad/s | m/s] per joint from which the joint can still stop before
    ``margin`` off its limit: the command is held for ``period`` [s], then it falls by ``max_acceleration``·period
    per period. With room d = limit − margin − q this is v with v·period + v²/(2a) = d (0 when d <= 0, so a joint
    at or past its margin may only move inwards); infinite limits give infinite bounds. Following the bound, the
    next step's bound is at most a·period lower, so the acceleration limit can always be kept."""
    a, squared = float(max_acceleration), period * period
    room_up = np.maximum(upper - margin - q, 0.0)
    room_down = np.maximum(q - lower - margin, 0.0)
    return (a * (period - np.sqrt(squared + 2.0 * room_down / a)),
            a * (np.sqrt(squared + 2.0 * room_up / a) - period))


def limit_command(desired: np.ndarray, previous: np.ndarray, lowest: np.ndarray, highest: np.ndarray,
                  max_acceleration: float, dt: float, linear_jacobian: np.ndarray, linear_cap: float,
                  angular_jacobian: np.ndarray, angular_cap: float):
    """(command, speed scale [0..1]): the command sent this step, satisfying every limit.

    The change from ``previous`` to ``desired`` [rad/s] is scaled so no joint changes faster than
    ``max_acceleration`` [rad/s²] over ``dt`` [s]; the result is clipped into [``lowest``, ``highest``] (velocity
    limits and :func:`stopping_bounds`, each bound containing 0), then scaled down as a whole until the tool speeds
    ``linear_jacobian``·command [m/s] and ``angular_jacobian``·command [rad/s] are within their caps (scaling
    towards 0 keeps the bounds). The hard limits win over the acceleration limit when they conflict. The speed
    scale is the last factor (1 = no cap bound)."""
    command = limit_acceleration(desired, previous, max_acceleration, dt)
    command = np.minimum(np.maximum(command, lowest), highest)
    scale = 1.0
    for jacobian, cap in ((linear_jacobian, linear_cap), (angular_jacobian, angular_cap)):
        tool = jacobian @ command
        speed = float(np.sqrt(tool @ tool))
        if speed * scale > cap:
            scale = cap / speed
    if scale < 1.0:
        command = command * scale
    return command, scale
