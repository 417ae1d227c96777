"""The fakenect dump writer against fakenect's file format, parsed here by hand, and the Kinect driver core
playing such a dump back through fakenect's libfreenect (the real C library, via ctypes), plus the clear errors
without a Kinect. fakenect keeps its playback state in globals: one playback per process, so one test plays."""
import re

import numpy as np
import pytest

from jaco_hand_teleop.camera.disparity import disparity_lut, mm_to_disparity
from jaco_hand_teleop.camera.fakenect_dump import write_fakenect_dump
from jaco_hand_teleop.camera.hand_scene import HandPose, Scene
from jaco_hand_teleop.camera.kinect_config import KinectConfig
from jaco_hand_teleop.camera.kinect_driver import FAKENECT_LIBRARY, FREENECT_LIBRARY, KinectV1
from jaco_hand_teleop.camera.renderer import render_scene
from jaco_hand_teleop.config_loading import load_config
from jaco_hand_teleop.errors import ConfigError, HardwareError


@pytest.fixture(scope="module")
def frames():
    scenes = (Scene(hand=HandPose(openness=1.0)), Scene(hand=HandPose(openness=0.0)), Scene(hand=None))
    return [render_scene(s, rng=np.random.default_rng(i)) for i, s in enumerate(scenes)]


def test_dump_files_follow_fakenects_format(tmp_path, frames):
    count = write_fakenect_dump(str(tmp_path), [(0.5 + i / 30, f.depth_mm, f.rgb if i else None)
                                                for i, f in enumerate(frames)])
    names = (tmp_path / "INDEX.txt").read_text().splitlines()
    assert count == len(names) == 5
    assert [n[0] for n in names] == ["d", "d", "r", "d", "r"]
    seconds = [float(re.fullmatch(r"[dr]-([0-9.]+)-[0-9]+\.p[gp]m", n).group(1)) for n in names]
    np.testing.assert_allclose(seconds, [0.5, 0.5 + 1 / 30, 0.5 + 1 / 30, 0.5 + 2 / 30, 0.5 + 2 / 30], atol=1e-6)
    depth_file = (tmp_path / names[1]).read_bytes()
    header, body = depth_file.split(b"\n", 1)
    assert header == b"P5 640 480 65535" and len(body) == 640 * 480 * 2
    raw = np.frombuffer(body, "<u2").reshape(480, 640)        # little-endian, not PGM's big-endian
    np.testing.assert_array_equal(raw, mm_to_disparity(frames[1].depth_mm))
    header, body = (tmp_path / names[2]).read_bytes().split(b"\n", 1)
    assert header == b"P6 640 480 255"
    np.testing.assert_array_equal(np.frombuffer(body, np.uint8).reshape(480, 640, 3), frames[1].rgb)


def test_fakenect_playback_gives_back_the_rendered_frames(tmp_path, frames, monkeypatch):
    write_fakenect_dump(str(tmp_path), [(i / 30, f.depth_mm, f.rgb) for i, f in enumerate(frames)])
    monkeypatch.setenv("FAKENECT_PATH", str(tmp_path))
    kinect = KinectV1(FAKENECT_LIBRARY, depth=True, rgb=True)
    depths, rgbs = [], []
    try:
        for _ in range(50):
            if not kinect.process_events():
                break
            depth, rgb = kinect.take_depth(), kinect.take_rgb()
            if depth is not None:
                depths.append(disparity_lut(0.4, 4.0)[depth[0]])
            if rgb is not None:
                rgbs.append(rgb[0])
    finally:
        kinect.close()
    assert len(depths) == len(rgbs) == 3
    for got, frame in zip(depths, frames):
        assert np.abs(got.astype(int) - frame.depth_mm.astype(int)).max() <= 1
    for got, frame in zip(rgbs, frames):
        np.testing.assert_array_equal(got, frame.rgb)


def test_no_kinect_gives_one_clear_line():
    with pytest.raises(HardwareError) as err:
        KinectV1(FREENECT_LIBRARY).close()
    message = str(err.value)
    assert "Kinect" in message and "FAKENECT_PATH" in message and "\n" not in message


def test_missing_library_is_a_hardware_error():
    with pytest.raises(HardwareError, match="cannot load libfreenect"):
        KinectV1("/nonexistent/libfreenect.so.0.5")


def test_kinect_config_rejects_an_empty_range():
    with pytest.raises(ConfigError, match="min_range"):
        load_config(KinectConfig, {"min_range": 2.0, "max_range": 1.0}, section="kinect")
    with pytest.raises(ConfigError, match="device_index"):
        load_config(KinectConfig, {"device_index": -1}, section="kinect")
