"""Frame-to-frame track of the palm centre: predicts where to search first and when to give up (full search)."""
from dataclasses import dataclass
from typing import Optional

import numpy as np

from jaco_hand_teleop.detection.detector_config import DetectorConfig

MAX_PREDICTION_STEP = 0.1  # [s] velocity is extrapolated over at most this long


@dataclass(frozen=True)
class TrackPrediction:
    """Where the palm centre is expected in the next frame."""

    position: np.ndarray  # [m] camera frame
    window: float         # [m] lateral half-width of the search window
    depth_window: float   # [m] depth half-range of the search window
    max_jump: float       # [m] farthest a detection may be from ``position`` to continue the track


class HandTracker:
    """Constant-velocity track of the palm centre; ``stamp`` [s] always comes from the caller."""

    def __init__(self, cfg: DetectorConfig):
        self._cfg = cfg
        self._position: Optional[np.ndarray] = None
        self._velocity = np.zeros(3)
        self._stamp = 0.0
        self._seen = 0.0  # [s] stamp of the last detection

    def predict(self, stamp: float) -> Optional[TrackPrediction]:
        """The expected palm position at ``stamp`` [s], or None when there is no live track."""
        if self._position is None:
            return None
        if stamp - self._seen > self._cfg.track_timeout or stamp < self._stamp:
            self.reset()
            return None
        dt = min(stamp - self._stamp, MAX_PREDICTION_STEP)
        return TrackPrediction(position=self._position + self._velocity * dt, window=self._cfg.track_window,
                               depth_window=self._cfg.track_depth_window, max_jump=self._cfg.track_max_jump)

    def update(self, stamp: float, position: Optional[np.ndarray]) -> None:
        """Record the palm ``position`` [m] detected at ``stamp`` [s] (None: no hand in this frame)."""
        if position is None:
            return
        position = np.asarray(position, float)
        if self._continues(stamp, position):
            self._velocity = (position - self._position) / (stamp - self._stamp)
        else:  # a new track: a jump (another object, or the hand found again elsewhere) has no velocity
            self._velocity = np.zeros(3)
        self._position, self._stamp, self._seen = position, stamp, stamp

    def reset(self) -> None:
        """Forget the track: the next frame gets a full search."""
        self._position = None
        self._velocity = np.zeros(3)

    def _continues(self, stamp: float, position: np.ndarray) -> bool:
        """Whether ``position`` [m] at ``stamp`` [s] lies within track_max_jump of the track's prediction."""
        if self._position is None or stamp <= self._stamp:
            return False
        predicted = self._position + self._velocity * min(stamp - self._stamp, MAX_PREDICTION_STEP)
        return float(np.linalg.norm(position - predicted)) <= self._cfg.track_max_jump
