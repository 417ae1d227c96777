"""Fixed-rate pacing of the control loop against an injected clock (so the node and the tests pace alike)."""
from typing import Callable


class RatePacer:
    """Deadlines every ``period`` [s] on ``clock()`` [s]; :meth:`wait` sleeps (``sleep(seconds)``) until the next.
    A late wake-up keeps the schedule (the next cycle comes sooner, so the average rate holds: the Jaco needs
    100 points per second), but one more than ``max_lag`` periods late re-anchors it instead of bursting to catch up
    (a burst would fill a device FIFO such as the Jaco's)."""

    def __init__(self, period: float, clock: Callable[[], float], sleep: Callable[[float], None],
                 max_lag: float = 2.0):
        if not period > 0:
            raise ValueError(f"period must be > 0 s, got {period!r}")
        self.period, self.clock, self.sleep, self.max_lag = float(period), clock, sleep, float(max_lag)
        self.deadline = clock() + self.period
        self.overruns = 0

    def wait(self) -> float:
        """Sleep until the next deadline; returns the clock [s] on waking."""
        remaining = self.deadline - self.clock()
        if remaining > 0:
            self.sleep(remaining)
        now = self.clock()
        if now - self.deadline > self.max_lag * self.period:
            self.overruns += 1
            self.deadline = now + self.period
        else:
            self.deadline += self.period
        return now
