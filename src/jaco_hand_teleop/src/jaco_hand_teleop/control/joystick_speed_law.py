"""Joystick mode (thesis 2.1): a dead-zone sphere around the engage point, speed rising continuously outside it."""
import numpy as np


def joystick_speed(distance: float, radius: float, ramp: float, max_speed: float) -> float:
    """Tool speed [m/s] for a palm ``distance`` [m] from the centre: 0 inside the sphere of ``radius`` [m], then a
    smoothstep rising over ``ramp`` [m] (continuous, with zero slope at both ends) to ``max_speed`` [m/s]."""
    x = min(max((distance - radius) / ramp, 0.0), 1.0)
    return max_speed * x * x * (3.0 - 2.0 * x)


def joystick_velocity(offset: np.ndarray, radius: float, ramp: float, max_speed: float) -> np.ndarray:
    """Tool linear velocity [m/s] along ``offset`` [m] (palm minus sphere centre, in the robot base frame)."""
    offset = np.asarray(offset, float)
    distance = float(np.linalg.norm(offset))
    if distance <= radius:
        return np.zeros(3)
    return offset / distance * joystick_speed(distance, radius, ramp, max_speed)
