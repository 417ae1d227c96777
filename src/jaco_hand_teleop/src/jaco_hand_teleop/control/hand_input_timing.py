"""How late is the hand input, measured against the camera's own rhythm? The period is the median of the recent
arrival intervals of new observations; a gap (slow down, keep the engagement) and a loss (stop, hand_lost) are
stated in periods, and the period is bounded by a floor and a ceiling. Ages use the local arrival time, so a clock
offset between the camera's host and this one does not matter; the spread of (arrival - stamp) bounds how much
later than usual an observation may come (its image delayed in the pipeline)."""
from collections import deque
from typing import Optional, Tuple

import numpy as np

WINDOW = 30          # [observations] arrival intervals in the period median (1 s at 30 Hz)
LATENCY_WINDOW = 300  # [observations] (arrival - stamp) samples whose minimum is the usual latency (10 s at 30 Hz)
MIN_INTERVALS = 3    # before this many intervals, the period is the ceiling


class HandInputTiming:
    """Feed :meth:`arrived` once per new observation; ask :meth:`gap`, :meth:`lost` with the input age."""

    def __init__(self, period_range: Tuple[float, float], gap_periods: float, lost_periods: float):
        self.period_range = (float(period_range[0]), float(period_range[1]))
        self.gap_periods, self.lost_periods = float(gap_periods), float(lost_periods)
        self._intervals: deque = deque(maxlen=WINDOW)
        self._latencies: deque = deque(maxlen=LATENCY_WINDOW)
        self._last_arrival: Optional[float] = None
        self._update()

    def reset(self) -> None:
        """Forget the measured period and latencies (e.g. when the camera may have changed)."""
        self._intervals.clear()
        self._latencies.clear()
        self._last_arrival = None
        self._update()

    def arrived(self, arrival: float, stamp: float) -> float:
        """Record a new observation arriving at ``arrival`` [s, local clock] with image ``stamp`` [s, the camera
        host's clock]; returns how much later than the usual latency it came [s] (>= 0)."""
        if self._last_arrival is not None and arrival > self._last_arrival:
            self._intervals.append(arrival - self._last_arrival)
        self._last_arrival = arrival
        latency = arrival - stamp
        self._latencies.append(latency)
        self._update()
        return latency - min(self._latencies)

    def _update(self) -> None:
        """Recompute the figures below once per observation (the regulator reads them at every step)."""
        low, high = self.period_range
        if len(self._intervals) < MIN_INTERVALS:
            self._period = high
            self._gap_after = self.gap_periods * high
        else:
            intervals = np.fromiter(self._intervals, float, len(self._intervals))
            median, spread = np.percentile(intervals, (50.0, 90.0))
            self._period = float(min(max(median, low), high))
            self._gap_after = min(max(self.gap_periods * self._period, float(spread)), self.gap_periods * high)

    @property
    def period(self) -> float:
        """The camera's measured period [s]: the median of the recent arrival intervals, within the floor and
        ceiling (the ceiling until there are a few intervals)."""
        return self._period

    @property
    def gap_after(self) -> float:
        """Input older than this [s] slows the arm down (the engagement is kept): ``gap_periods`` periods, or
        the 90th percentile of the recent arrival intervals when they vary more (a busy machine), at most
        ``gap_periods`` times the period's ceiling."""
        return self._gap_after

    @property
    def lost_after(self) -> float:
        """Input older than this [s] is a loss: hand_lost, the arm stopped."""
        return self.lost_periods * self._period
