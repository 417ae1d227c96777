"""The One Euro filter (Casiez et al., CHI 2012) for a vector signal: low lag when moving, smooth when still."""
import math
from typing import Optional

import numpy as np


def smoothing_factor(cutoff: float, dt: float) -> float:
    """Exponential smoothing factor [0..1] of a first-order low-pass at ``cutoff`` [Hz] sampled every ``dt`` [s]."""
    tau = 1.0 / (2.0 * math.pi * cutoff)
    return 1.0 / (1.0 + tau / dt)


class OneEuroFilter:
    """Adaptive low-pass: cutoff [Hz] = ``min_cutoff`` + ``beta`` * |filtered speed| (speed in units/s).

    ``beta`` [Hz per unit/s] trades jitter (small) against lag (large); ``d_cutoff`` [Hz] smooths the speed."""

    def __init__(self, min_cutoff: float, beta: float, d_cutoff: float):
        self.min_cutoff, self.beta, self.d_cutoff = float(min_cutoff), float(beta), float(d_cutoff)
        self._x: Optional[np.ndarray] = None
        self._dx: Optional[np.ndarray] = None
        self._t = 0.0

    def reset(self) -> None:
        """Forget the history: the next sample passes through unfiltered."""
        self._x = self._dx = None

    @property
    def value(self) -> Optional[np.ndarray]:
        """The latest filtered value (None before the first sample)."""
        return None if self._x is None else self._x.copy()

    def __call__(self, x: np.ndarray, t: float) -> np.ndarray:
        """Filtered value of sample ``x`` taken at ``t`` [s]; a sample not newer than the last one changes nothing."""
        x = np.asarray(x, float)
        if self._x is None:
            self._x, self._dx, self._t = x.copy(), np.zeros_like(x), float(t)
            return self._x.copy()
        dt = float(t) - self._t
        if dt <= 0.0:
            return self._x.copy()
        a_d = smoothing_factor(self.d_cutoff, dt)
        self._dx = self._dx + a_d * ((x - self._x) / dt - self._dx)
        cutoff = self.min_cutoff + self.beta * float(np.linalg.norm(self._dx))
        self._x = self._x + smoothing_factor(cutoff, dt) * (x - self._x)
        self._t = float(t)
        return self._x.copy()
