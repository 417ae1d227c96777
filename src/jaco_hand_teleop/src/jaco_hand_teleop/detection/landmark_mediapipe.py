"""MediaPipe Hands (the legacy ``solutions.hands`` API of mediapipe 0.10.14, whose wheel carries its models and runs
offline) as a function from an RGB image to :class:`HandLandmarks`. The only module that imports mediapipe."""
import os
from typing import List

import numpy as np

from jaco_hand_teleop.detection.landmark_detector_config import LandmarkDetectorConfig
from jaco_hand_teleop.detection.landmark_geometry import LANDMARK_COUNT, HandLandmarks
from jaco_hand_teleop.errors import TeleopError


class LandmarkModelUnavailable(TeleopError, RuntimeError):
    """mediapipe cannot be imported (not installed, or installed with dependencies that break it)."""


class MediaPipeHands:
    """MediaPipe's palm detector + hand landmark model. ``static_image``: every image is detected on its own
    (photos); otherwise the model tracks the hand from frame to frame and runs the palm detector only when it
    loses it (video; several times faster)."""

    def __init__(self, cfg: LandmarkDetectorConfig, static_image: bool):
        os.environ.setdefault("GLOG_minloglevel", "2")  # MediaPipe's C++ start-up chatter
        try:
            from mediapipe.python.solutions import hands  # pylint: disable=import-outside-toplevel
        except ImportError as exc:
            raise LandmarkModelUnavailable(f"the landmark detector needs mediapipe 0.10.14 ({exc}); install it with "
                                           "`make build` (requirements-nodeps.txt)") from None
        self._hands = hands.Hands(static_image_mode=static_image, max_num_hands=cfg.max_hands,
                                  model_complexity=cfg.model_complexity,
                                  min_detection_confidence=cfg.min_detection_confidence,
                                  min_tracking_confidence=cfg.min_tracking_confidence)

    def __call__(self, rgb: np.ndarray) -> List[HandLandmarks]:
        """Hands in ``rgb`` (HxWx3 uint8, RGB order), pixels in that image's [px]."""
        height, width = rgb.shape[:2]
        result = self._hands.process(np.ascontiguousarray(rgb))
        if not result.multi_hand_landmarks:
            return []
        found = []
        for image_lm, world_lm, handedness in zip(result.multi_hand_landmarks, result.multi_hand_world_landmarks,
                                                  result.multi_handedness):
            pixels = np.array([(p.x * width, p.y * height) for p in image_lm.landmark], float)
            shape = np.array([(p.x, p.y, p.z) for p in world_lm.landmark], float)
            if pixels.shape[0] != LANDMARK_COUNT:
                continue
            best = handedness.classification[0]
            # the legacy model labels hands as seen in a mirrored (selfie) image: in a camera's own view, which
            # every ROS camera driver publishes, its "Left" is a right hand
            right_hand = best.label == "Left"
            found.append(HandLandmarks(pixels=pixels, shape=shape, right_hand=right_hand, score=float(best.score)))
        return found

    def close(self) -> None:
        """Frees the model's graph."""
        self._hands.close()
