"""The command watchdog: a velocity command is only valid for ``timeout`` seconds after it arrived."""
import math


class CommandWatchdog:
    """Tracks the arrival time of the last valid command. Unlike ros_control's JointGroupVelocityController, which
    re-applies its last command forever, a stale command here means: command zero."""

    def __init__(self, timeout: float):
        """``timeout`` [s] > 0."""
        if not timeout > 0:
            raise ValueError(f"watchdog timeout must be > 0 s, got {timeout!r}")
        self.timeout = float(timeout)
        self.last_feed = -math.inf   # [s] arrival time of the last valid command
        self.trips = 0               # how many times a fresh command went stale
        self._fresh = False

    def feed(self, time: float) -> None:
        """A valid command arrived at ``time`` [s]."""
        self.last_feed = float(time)

    def reset(self) -> None:
        """Forget the last command (after a hold, a trajectory or a reconnection): stale until the next feed."""
        self.last_feed = -math.inf
        self._fresh = False

    def fresh(self, time: float) -> bool:
        """True while the last command is younger than the timeout at ``time`` [s]; counts a trip on each
        fresh -> stale transition."""
        fresh = time - self.last_feed < self.timeout
        if self._fresh and not fresh:
            self.trips += 1
        self._fresh = fresh
        return fresh
