"""Achieved loop rate and jitter over a sliding window of cycle start times (pure)."""
from collections import deque
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class LoopSummary:
    rate: float            # [Hz] cycles per second over the window
    jitter_median: float   # [s] median |period - nominal|
    jitter_p99: float      # [s] 99th percentile |period - nominal|
    cycles: int            # periods in the window


class LoopStatistics:
    """Collects cycle start times [s] and summarises the last ``window`` periods against ``nominal_period`` [s]."""

    def __init__(self, nominal_period: float, window: int = 1000):
        self.nominal_period = float(nominal_period)
        self._starts = deque(maxlen=window + 1)

    def add(self, start: float) -> None:
        self._starts.append(float(start))

    def summary(self) -> LoopSummary:
        if len(self._starts) < 2:
            return LoopSummary(0.0, 0.0, 0.0, 0)
        starts = np.array(self._starts)
        periods = np.diff(starts)
        jitter = np.abs(periods - self.nominal_period)
        return LoopSummary(rate=len(periods) / (starts[-1] - starts[0]), jitter_median=float(np.median(jitter)),
                           jitter_p99=float(np.percentile(jitter, 99)), cycles=len(periods))
