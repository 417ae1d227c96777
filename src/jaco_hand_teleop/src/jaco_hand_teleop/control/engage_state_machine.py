"""Engage and clutch (thesis 2.1): the hand must hold still for a dwell time before the session engages; losing
the hand for longer than ``reacquire_time``, or moving it farther than ``disengage_distance`` from where it
engaged, disengages. Re-engaging re-centres, so the user can re-clutch at the edge of the camera's view. A hand
that comes back within ``reacquire_time`` (a dropped frame, a late observation) resumes the same engagement;
after :meth:`drop` (implausible input) it never does."""
import enum
from typing import Optional

import numpy as np


class EngagePhase(enum.Enum):
    """Where the session is."""

    IDLE = "idle"          # no usable hand, not engaged since start
    ENGAGING = "engaging"  # a hand is there, waiting for it to be still for the dwell time
    ENGAGED = "engaged"    # palm displacement drives the tool
    LOST = "lost"          # was engaged, the hand is gone (or moved too far): re-engage to continue


class EngageStateMachine:
    """Feed :meth:`update` with every step's hand state; ``centre`` is the palm position at engage [m]."""

    def __init__(self, dwell: float, still_radius: float, disengage_distance: float, reacquire_time: float = 0.0):
        self.dwell, self.still_radius, self.disengage_distance = float(dwell), float(still_radius), \
            float(disengage_distance)
        self.reacquire_time = float(reacquire_time)
        self.phase = EngagePhase.IDLE
        self.centre: Optional[np.ndarray] = None
        self._anchor: Optional[np.ndarray] = None
        self._since = 0.0
        self._lost_since: Optional[float] = None   # [s] when an engaged hand went missing; None = not resumable

    def drop(self) -> None:
        """Disengage for good (implausible input: nothing to resume): the next hand must engage afresh."""
        if self.phase in (EngagePhase.ENGAGED, EngagePhase.LOST):
            self.phase = EngagePhase.LOST
        else:
            self.phase = EngagePhase.IDLE
        self._lost_since = None

    def update(self, palm: Optional[np.ndarray], now: float) -> bool:
        """``palm`` [m] (any fixed frame) or None when no usable hand; ``now`` [s]. True on the step that engages."""
        if palm is None:
            if self.phase == EngagePhase.ENGAGED:
                self.phase, self._lost_since = EngagePhase.LOST, float(now)
            elif self.phase != EngagePhase.LOST:
                self.phase = EngagePhase.IDLE
            return False
        palm = np.asarray(palm, float)
        if self.phase == EngagePhase.LOST and self._lost_since is not None:
            if now - self._lost_since <= self.reacquire_time:
                self.phase = EngagePhase.ENGAGED     # back in time: same centre, no re-clutch
            self._lost_since = None
        if self.phase == EngagePhase.ENGAGED:
            if 0.0 < self.disengage_distance < float(np.linalg.norm(palm - self.centre)):
                self.phase = EngagePhase.LOST
            return False
        if self.phase != EngagePhase.ENGAGING or np.linalg.norm(palm - self._anchor) > self.still_radius:
            self.phase, self._anchor, self._since = EngagePhase.ENGAGING, palm.copy(), float(now)
        if now - self._since >= self.dwell:
            self.phase, self.centre = EngagePhase.ENGAGED, palm.copy()
            return True
        return False
