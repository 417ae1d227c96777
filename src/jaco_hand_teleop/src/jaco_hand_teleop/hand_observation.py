"""The detected hand, as the core sees it (the pure twin of ``jaco_hand_teleop/HandObservation``)."""
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

_NO_ROTATION = (0.0, 0.0, 0.0, 1.0)


@dataclass(frozen=True)
class HandObservation:
    """One detection of the user's hand in one camera frame.

    Frames: ``position`` and ``orientation`` are in the camera's optical frame (x right, y down, z forward).
    The palm frame has z = palm normal (out of the palm, towards the camera when the palm faces it) and
    x = from the palm centre towards the middle finger.
    """

    stamp: float                       # [s] time of the image the detection came from
    present: bool                      # a hand was found
    position: np.ndarray = field(default_factory=lambda: np.zeros(3))   # palm centre [m]
    orientation: np.ndarray = field(default_factory=lambda: np.array(_NO_ROTATION))  # quaternion (x, y, z, w)
    orientation_confidence: float = 0.0  # [0..1]; 0 = orientation unknown
    is_open: bool = True               # open hand (True) or closed fist (False)
    open_confidence: float = 0.0       # [0..1]
    confidence: float = 0.0            # [0..1] that this is a hand at all
    u: int = 0                         # palm centre column [px]
    v: int = 0                         # palm centre row [px]
    received: Optional[float] = None   # [s] local time it arrived at the consumer (None = unknown: use stamp)

    @staticmethod
    def absent(stamp: float) -> "HandObservation":
        """An observation saying that no hand was seen at ``stamp`` [s]."""
        return HandObservation(stamp=stamp, present=False)

    def is_finite(self) -> bool:
        """True when every numeric field is finite (a NaN anywhere makes the observation unusable)."""
        values = np.concatenate([np.asarray(self.position, float).ravel(), np.asarray(self.orientation, float).ravel(),
                                 [self.stamp, self.orientation_confidence, self.open_confidence, self.confidence,
                                  0.0 if self.received is None else self.received]])
        return bool(np.all(np.isfinite(values)))
