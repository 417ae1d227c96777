"""One Euro smoothing for orientations: slerp towards each new sample by the One Euro factor of the angular speed."""
from typing import Optional

import numpy as np
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.control.one_euro_filter import smoothing_factor


class OrientationSmoother:
    """Quaternion (x, y, z, w) counterpart of :class:`OneEuroFilter`; ``beta`` in [Hz per rad/s]."""

    def __init__(self, min_cutoff: float, beta: float, d_cutoff: float):
        self.min_cutoff, self.beta, self.d_cutoff = float(min_cutoff), float(beta), float(d_cutoff)
        self._r: Optional[Rotation] = None
        self._speed = 0.0
        self._t = 0.0

    def reset(self) -> None:
        """Forget the history: the next sample passes through unfiltered."""
        self._r = None

    def __call__(self, quaternion: np.ndarray, t: float) -> Rotation:
        """Smoothed orientation for the sample ``quaternion`` (x, y, z, w) taken at ``t`` [s]."""
        sample = Rotation.from_quat(np.asarray(quaternion, float))
        if self._r is None:
            self._r, self._speed, self._t = sample, 0.0, float(t)
            return self._r
        dt = float(t) - self._t
        if dt <= 0.0:
            return self._r
        step = (self._r.inv() * sample).as_rotvec()          # [rad] in the smoothed frame, shortest way
        self._speed += smoothing_factor(self.d_cutoff, dt) * (float(np.linalg.norm(step)) / dt - self._speed)
        alpha = smoothing_factor(self.min_cutoff + self.beta * self._speed, dt)
        self._r = self._r * Rotation.from_rotvec(alpha * step)
        self._t = float(t)
        return self._r
