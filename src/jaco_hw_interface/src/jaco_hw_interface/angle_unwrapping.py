"""Turn raw actuator angles (Kinova reports degrees that may exceed 360 or jump by whole turns) into continuous
joint angles [rad] that match the URDF's joint ranges (pure)."""
from typing import Optional, Sequence

import numpy as np

TWO_PI = 2.0 * np.pi


class AngleUnwrapper:
    """The first reading is mapped by whole turns into each joint's [lower, upper] range (into [0, 2 pi) for
    continuous joints); later readings are kept continuous with the previous one (steps < pi)."""

    def __init__(self, lower: Sequence[float], upper: Sequence[float]):
        self.lower = np.asarray(lower, float)
        self.upper = np.asarray(upper, float)
        self.previous: Optional[np.ndarray] = None

    def _first(self, raw: np.ndarray) -> np.ndarray:
        base = np.where(np.isfinite(self.lower), self.lower, 0.0)
        mapped = base + np.mod(raw - base, TWO_PI)
        # a limited joint whose reading lies just below its lower limit stays there rather than a turn above it
        below = np.isfinite(self.upper) & (mapped > self.upper) & (mapped - TWO_PI >= base - np.pi)
        return np.where(below, mapped - TWO_PI, mapped)

    def update(self, raw_radians: Sequence[float]) -> np.ndarray:
        """The continuous angles [rad] for the raw readings [rad]."""
        raw = np.asarray(raw_radians, float)
        if self.previous is None:
            angles = self._first(raw)
        else:
            angles = self.previous + np.mod(raw - self.previous + np.pi, TWO_PI) - np.pi
        self.previous = angles
        return angles.copy()
