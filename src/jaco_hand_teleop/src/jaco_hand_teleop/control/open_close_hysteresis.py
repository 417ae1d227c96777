"""Open/closed hand decision that changes only after the new state holds for a number of frames (no chatter)."""


class OpenCloseHysteresis:
    """Debounces the detector's open/closed flag; frames below ``min_confidence`` [0..1] are ignored."""

    def __init__(self, frames_to_switch: int, min_confidence: float, initially_open: bool = True):
        self.frames_to_switch = int(frames_to_switch)
        self.min_confidence = float(min_confidence)
        self._initial = bool(initially_open)
        self.is_open = self._initial
        self._count = 0

    def reset(self) -> None:
        """Back to the initial state."""
        self.is_open, self._count = self._initial, 0

    def update(self, is_open: bool, confidence: float) -> bool:
        """Feed one frame's decision; return the debounced state (True = open)."""
        if confidence < self.min_confidence:
            return self.is_open
        if bool(is_open) == self.is_open:
            self._count = 0
        else:
            self._count += 1
            if self._count >= self.frames_to_switch:
                self.is_open, self._count = bool(is_open), 0
        return self.is_open
