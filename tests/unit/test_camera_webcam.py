"""Webcam pieces: their YAMLs, intrinsics from a field of view and from a camera_calibration YAML, video file playback through
OpenCV, colour Image messages decoded, and the launch files that select the landmark detector."""
import math
import os
import sys

import numpy as np
import pytest
import roslaunch.config
from sensor_msgs.msg import Image

from jaco_hand_teleop.camera.webcam_calibration import calibration_from_fov, load_calibration
from jaco_hand_teleop.camera.webcam_config import WebcamConfig
from jaco_hand_teleop.camera.webcam_source import WebcamSource, is_camera
from jaco_hand_teleop.config_loading import load_config, load_yaml_section
from jaco_hand_teleop.detection.landmark_detector_config import LandmarkDetectorConfig
from jaco_hand_teleop.detection.landmark_image_decoding import InvalidColourImage, rgb_from_msg
from jaco_hand_teleop.errors import ConfigError, HardwareError

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data"))
import hands_rgb_set  # noqa: E402  pylint: disable=wrong-import-position

LAUNCH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "launch")
# the format cameracalibrator.py writes (ROS camera_calibration tutorial's example)
CALIBRATION = """image_width: 640
image_height: 480
camera_name: narrow_stereo
camera_matrix:
  rows: 3
  cols: 3
  data: [628.1, 0, 323.3, 0, 631.5, 241.7, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.098, -0.212, 0.0014, 0.0027, 0.0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [640.2, 0, 324.9, 0, 0, 643.4, 241.9, 0, 0, 0, 1, 0]
"""


def test_field_of_view_puts_the_edge_rays_on_the_image_edges():
    calibration = calibration_from_fov(640, 480, math.radians(70.0))
    k = calibration.intrinsics
    edge = np.array([math.tan(math.radians(35.0)), 0.0, 1.0])
    u, v = k.project(edge)
    assert u == pytest.approx(639.5) and v == pytest.approx(239.5)  # the right edge of the last pixel column
    assert k.fx == k.fy and not any(calibration.distortion)


def test_calibration_yaml_is_read_and_scaled_to_the_streamed_size(tmp_path):
    path = tmp_path / "ost.yaml"
    path.write_text(CALIBRATION)
    calibration = load_calibration(str(path))
    k = calibration.intrinsics
    assert (k.width, k.height, k.fx, k.fy, k.cx, k.cy) == (640, 480, 628.1, 631.5, 323.3, 241.7)
    assert calibration.distortion_model == "plumb_bob"
    assert calibration.distortion == (0.098, -0.212, 0.0014, 0.0027, 0.0)
    half = calibration.scaled_to(320, 240).intrinsics
    # the same ray hits the same place of the half-size image (pixel centres at (i + 0.5) / 2 - 0.5)
    ray = np.array([0.2, -0.1, 1.0])
    full_u, full_v = k.project(ray)
    assert tuple(half.project(ray)) == pytest.approx(((full_u + 0.5) / 2 - 0.5, (full_v + 0.5) / 2 - 0.5))
    with pytest.raises(ValueError, match="aspect ratio"):
        calibration.scaled_to(640, 360)


@pytest.mark.parametrize("text, key", [(CALIBRATION.replace("data: [628.1, 0, 323.3, 0, 631.5, 241.7, 0, 0, 1]",
                                                            "data: [1, 2]"), "camera_matrix"),
                                       (CALIBRATION.replace("image_width: 640", "image_width: -1"), "image_width"),
                                       (CALIBRATION.replace("plumb_bob", "fisheye"), "distortion_model"),
                                       ("[1, 2]", "mapping")])
def test_bad_calibration_files_name_the_file_and_the_key(tmp_path, text, key):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError, match=key) as error:
        load_calibration(str(path))
    assert "bad.yaml" in str(error.value) and "\n" not in str(error.value)
    with pytest.raises(ConfigError, match="gone.yaml"):
        load_calibration(str(tmp_path / "gone.yaml"))


def test_a_video_file_plays_every_frame_at_its_rate_and_rewinds():
    assert is_camera("0") and is_camera("/dev/video2") and not is_camera(hands_rgb_set.video_path("thumbs_up"))
    source = WebcamSource(hands_rgb_set.video_path("hand_landmarker"))
    assert source.is_file and source.frame_rate == pytest.approx(25.0)
    frames = []
    while (frame := source.read()) is not None:
        frames.append(frame)
    assert len(frames) == 202 and frames[0].shape == (360, 640, 3) and frames[0].dtype == np.uint8
    source.rewind()
    assert np.array_equal(source.read(), frames[0])
    source.close()


def test_a_missing_file_or_camera_is_one_line():
    with pytest.raises(HardwareError, match="no_such.mp4") as error:
        WebcamSource("/nonexistent/no_such.mp4")
    assert "\n" not in str(error.value)
    with pytest.raises(HardwareError, match="/dev/video63"):
        WebcamSource("/dev/video63")


def _image(encoding, pixels, step_padding=0):
    msg = Image(height=pixels.shape[0], width=pixels.shape[1], encoding=encoding)
    rows = pixels.reshape(pixels.shape[0], -1)
    msg.step = rows.shape[1] + step_padding
    msg.data = np.hstack([rows, np.zeros((rows.shape[0], step_padding), np.uint8)]).tobytes()
    return msg


def test_colour_messages_decode_to_rgb():
    rgb = np.random.default_rng(0).integers(0, 256, (4, 5, 3), dtype=np.uint8)
    assert np.array_equal(rgb_from_msg(_image("rgb8", rgb)), rgb)
    assert np.array_equal(rgb_from_msg(_image("bgr8", rgb[:, :, ::-1].copy(), step_padding=3)), rgb)
    bgra = np.dstack([rgb[:, :, ::-1], np.full((4, 5), 255, np.uint8)])
    assert np.array_equal(rgb_from_msg(_image("bgra8", bgra)), rgb)
    with pytest.raises(InvalidColourImage, match="mono8"):
        rgb_from_msg(_image("mono8", rgb[:, :, 0].copy()))
    short = _image("rgb8", rgb)
    short.data = short.data[:-1]
    with pytest.raises(InvalidColourImage, match="bytes"):
        rgb_from_msg(short)


def _load(name, *args, monkeypatch):
    monkeypatch.setattr(sys, "argv", ["roslaunch", *args])
    return roslaunch.config.load_config_default([os.path.join(LAUNCH, name)], None, verbose=False)


def test_detector_launch_selects_the_landmark_detector_with_optional_aligned_depth(monkeypatch):
    depth = _load("detector.launch", monkeypatch=monkeypatch)
    assert [n.type for n in depth.nodes] == ["hand_detector"]
    landmarks = _load("detector.launch", "detector:=landmarks", "rgb:=/cam/color",
                      "aligned_depth:=/cam/aligned_depth_to_color/image_raw", monkeypatch=monkeypatch)
    (node,) = landmarks.nodes
    assert node.type == "landmark_detector"
    assert dict(node.remap_args) == {"/camera/rgb/image_raw": "/cam/color",
                                     "/camera/rgb/camera_info": "/camera/rgb/camera_info",
                                     "/camera/depth/image_raw": "/cam/aligned_depth_to_color/image_raw"}
    assert landmarks.params["/landmark_detector/depth_image"].value is True
    assert not any(k.startswith("/hand_detector/") for k in landmarks.params)
    monocular = _load("detector.launch", "detector:=landmarks", monkeypatch=monkeypatch)
    assert monocular.params["/landmark_detector/depth_image"].value is False


def test_webcam_launch_arguments_override_the_yaml_only_when_given(monkeypatch):
    given = _load("webcam.launch", "device:=/videos/clip.mp4", "loop:=true", monkeypatch=monkeypatch)
    assert given.params["/webcam/device"].value == "/videos/clip.mp4" and given.params["/webcam/loop"].value is True
    assert given.params["/camera_mount/optical_frames"].value == ["camera_rgb_optical_frame"]
    default = _load("webcam.launch", monkeypatch=monkeypatch)
    assert default.params["/webcam/device"].value == "0" and default.params["/webcam/loop"].value is False


@pytest.mark.parametrize("name, section, cls", [("webcam.yaml", "webcam", WebcamConfig),
                                                ("landmark_detector.yaml", "landmark_detector",
                                                 LandmarkDetectorConfig)])
def test_the_yaml_sets_every_parameter_to_its_declared_default(name, section, cls):
    values = load_yaml_section(os.path.join(LAUNCH, "..", "config", name), section)
    assert set(values) == set(cls.__dataclass_fields__)
    assert load_config(cls, values, section=section) == cls()


def test_teleop_with_a_webcam_and_the_landmark_detector(monkeypatch):
    cfg = _load("teleop.launch", "camera:=webcam", "detector:=landmarks", "arm:=pybullet", monkeypatch=monkeypatch)
    assert {n.name for n in cfg.nodes} == {"webcam", "camera_mount", "landmark_detector", "regulator",
                                           "hw_interface", "robot_state_publisher"}
    assert cfg.params["/camera_mount/optical_frames"].value == ["camera_rgb_optical_frame"]
