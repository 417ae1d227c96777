"""The debug image tints the detected hand where the renderer drew it, also when the crop was sub-sampled."""
import numpy as np
import pytest

from jaco_hand_teleop.camera.hand_scene import HandPose, Scene
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH
from jaco_hand_teleop.camera.primitives import Part
from jaco_hand_teleop.camera.renderer import render_scene
from jaco_hand_teleop.detection.debug_image import debug_image
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.hand_detector import Detection, HandDetector
from jaco_hand_teleop.hand_observation import HandObservation

CAM = KINECT_V1_DEPTH


@pytest.mark.parametrize("z, sub_sampled", [(0.55, True), (1.15, False)])
def test_tint_covers_the_rendered_hand(z, sub_sampled):
    frame = render_scene(Scene(hand=HandPose((0.0, 0.0, z), openness=1.0)), CAM, np.random.default_rng(0),
                         with_rgb=False)
    detection = HandDetector(CAM, DetectorConfig()).detect(frame.depth_mm, 0.0)
    assert detection.observation.present and (detection.parts.step > 1) == sub_sampled
    plain = debug_image(frame.depth_mm, Detection(HandObservation.absent(0.0), "no hand"), CAM)
    annotated = debug_image(frame.depth_mm, detection, CAM)
    assert annotated.shape == (CAM.height, CAM.width, 3) and annotated.dtype == np.uint8
    tinted = np.any(annotated != plain, axis=2)
    tinted[:30] = False  # the status line
    hand = np.isin(frame.labels, (Part.PALM, Part.FINGER, Part.THUMB)) & (frame.depth_mm > 0)
    arm_or_hand = hand | np.isin(frame.labels, (Part.FOREARM, Part.UPPER_ARM))
    assert np.count_nonzero(tinted & hand) > 0.8 * np.count_nonzero(hand)
    assert np.count_nonzero(tinted & ~arm_or_hand) < 0.1 * np.count_nonzero(tinted)
