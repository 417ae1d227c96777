"""Bad frames never raise: they give "no hand" with a status; both depth encodings give the same hand."""
import numpy as np
import pytest
from sensor_msgs.msg import Image

from jaco_hand_teleop.camera.hand_scene import HandPose, Scene
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH
from jaco_hand_teleop.camera.renderer import render_scene
from jaco_hand_teleop.detection.depth_image import InvalidDepthImage
from jaco_hand_teleop.detection.depth_msg_decoding import depth_from_msg
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.hand_detector import HandDetector

CAM = KINECT_V1_DEPTH


@pytest.mark.parametrize("image, status", [
    (np.zeros((480, 640), np.uint16), "no depth"),
    (np.full((480, 640), np.nan, np.float32), "no depth"),
    (np.full((480, 640), np.inf, np.float32), "no depth"),
    (np.zeros((240, 320), np.uint16), "invalid image"),
    (np.zeros((480, 640, 3), np.uint16), "invalid image"),
    (np.zeros((480, 640), np.int32), "invalid image"),
    ([[1, 2], [3, 4]], "invalid image"),
    (None, "invalid image"),
])
def test_bad_frames_give_no_hand_and_a_status(image, status):
    det = HandDetector(CAM, DetectorConfig()).detect(image, 1.0)
    assert det.status == status
    assert not det.observation.present and det.observation.is_finite()
    if status == "invalid image":
        assert det.message  # says what is expected


def test_random_noise_never_raises():
    rng = np.random.default_rng(3)
    detector = HandDetector(CAM, DetectorConfig())
    for i in range(20):
        image = rng.integers(0, 5000, (480, 640)).astype(np.uint16)
        image[rng.random((480, 640)) < 0.3] = 0
        assert detector.detect(image, i / 30.0).observation.is_finite()


def test_float_metres_and_uint16_millimetres_give_the_same_hand():
    frame = render_scene(Scene(hand=HandPose((0.0, 0.0, 0.8))), CAM, np.random.default_rng(0), with_rgb=False)
    metres = np.where(frame.depth_mm > 0, frame.depth_mm / 1000.0, np.nan).astype(np.float32)
    a = HandDetector(CAM, DetectorConfig()).detect(frame.depth_mm, 0.0).observation
    b = HandDetector(CAM, DetectorConfig()).detect(metres, 0.0).observation
    assert a.present and b.present
    assert np.linalg.norm(a.position - b.position) < 0.002


def _msg(encoding, array, big_endian=False):
    msg = Image(height=array.shape[0], width=array.shape[1], encoding=encoding, is_bigendian=int(big_endian))
    data = array.astype(array.dtype.newbyteorder(">" if big_endian else "<"))
    msg.step = array.shape[1] * array.itemsize
    msg.data = data.tobytes()
    return msg


@pytest.mark.parametrize("big_endian", [False, True])
def test_depth_messages_decode_to_the_original_values(big_endian):
    depth = np.arange(12, dtype=np.uint16).reshape(3, 4) * 1000
    np.testing.assert_array_equal(depth_from_msg(_msg("16UC1", depth, big_endian)), depth)
    metres = np.linspace(0.5, 2.0, 12, dtype=np.float32).reshape(3, 4)
    np.testing.assert_array_equal(depth_from_msg(_msg("32FC1", metres, big_endian)), metres)


def test_depth_messages_with_a_wrong_encoding_or_size_are_refused_with_the_choices():
    with pytest.raises(InvalidDepthImage, match="16UC1"):
        depth_from_msg(_msg("rgb8", np.zeros((2, 2), np.uint8)))
    short = _msg("16UC1", np.zeros((4, 4), np.uint16))
    short.data = short.data[:-2]
    with pytest.raises(InvalidDepthImage, match="bytes"):
        depth_from_msg(short)


def test_a_track_predicted_beyond_the_image_falls_back_to_a_full_search():
    """A hand that rushes towards the camera and up predicts the next palm off the image: the empty tracking
    window (which made OpenCV crash the process) holds no candidate, and the full search finds the hand."""
    from jaco_hand_teleop.detection.candidate_segmentation import find_candidates
    from jaco_hand_teleop.detection.depth_image import prepare_depth
    frame = render_scene(Scene(hand=HandPose((0.0, 0.0, 0.8))), CAM, np.random.default_rng(0), with_rgb=False)
    image = prepare_depth(frame.depth_mm, CAM.width, CAM.height, 4, 0.4, 4.0)
    assert list(find_candidates(image, CAM.fx, CAM.fy, DetectorConfig(), (0, 0, 0, 160))) == []
    detector = HandDetector(CAM, DetectorConfig())
    detector.tracker.update(0.0, np.array([0.0, -0.3, 0.9]))
    detector.tracker.update(1 / 30, np.array([0.0, -0.4, 0.75]))  # 3 m/s up, 4.5 m/s nearer: off the image next
    prediction = detector.tracker.predict(2 / 30)
    (row0, _, row1, _), _ = detector._window(prediction, 4, (120, 160))
    assert row1 <= row0  # the window really is empty
    det = detector.detect(frame.depth_mm, 2 / 30)
    assert det.observation.present and not det.tracked
    assert np.linalg.norm(det.observation.position - frame.truth.position) < 0.03
