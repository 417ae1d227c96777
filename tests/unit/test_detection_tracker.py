"""The palm track: constant-velocity prediction, and a jump starts a new track without a velocity."""
import numpy as np

from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.hand_tracker import HandTracker


def test_a_steady_hand_is_extrapolated_at_its_velocity():
    tracker = HandTracker(DetectorConfig())
    tracker.update(0.0, [0.0, 0.0, 0.8])
    tracker.update(0.1, [0.03, 0.0, 0.8])  # 0.3 m/s to the right
    assert np.allclose(tracker.predict(0.15).position, [0.045, 0.0, 0.8])


def test_a_jump_farther_than_track_max_jump_starts_a_track_that_stands_still():
    cfg = DetectorConfig()
    tracker = HandTracker(cfg)
    tracker.update(0.0, [0.0, 0.0, 0.8])
    tracker.update(1 / 30, [0.0, 0.0, 0.8 - 1.5 * cfg.track_max_jump])  # another object, nearer
    assert np.allclose(tracker.predict(2 / 30).position, [0.0, 0.0, 0.8 - 1.5 * cfg.track_max_jump])
