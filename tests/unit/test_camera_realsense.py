"""The RealSense driver on recordings written through pyrealsense2's software device (no camera needed): the
device's depth units become millimetres, depth stays where it was after the alignment to colour, the
intrinsics are the recorded ones, and a missing camera or recording is one clear error."""
import numpy as np
import pytest

rs = pytest.importorskip("pyrealsense2")

from jaco_hand_teleop.camera.hand_scene import HandPose, Scene  # noqa: E402
from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics, KINECT_V1_DEPTH  # noqa: E402
from jaco_hand_teleop.camera.realsense_config import RealSenseConfig  # noqa: E402
from jaco_hand_teleop.camera.realsense_driver import RealSense, depth_units_to_mm  # noqa: E402
from jaco_hand_teleop.camera.realsense_recording import write_recording  # noqa: E402
from jaco_hand_teleop.camera.renderer import render_scene  # noqa: E402
from jaco_hand_teleop.errors import ConfigError, HardwareError  # noqa: E402


def test_depth_units_become_millimetres():
    raw = np.array([[0, 8, 8000, 65535]], np.uint16)
    np.testing.assert_array_equal(depth_units_to_mm(raw, 0.000125), [[0, 1, 1000, 8192]])   # SR305: 1/8 mm
    np.testing.assert_array_equal(depth_units_to_mm(raw, 0.001), raw)                        # D4xx: 1 mm
    np.testing.assert_array_equal(depth_units_to_mm(np.array([[40000]], np.uint16), 0.0025), [[65535]])  # saturates


def _play(path, **cfg):
    camera = RealSense(RealSenseConfig(bag=str(path), **cfg))
    frames = []
    try:
        while (frame := camera.read(0.3)) is not None:   # a recording delivers at once; then it has ended
            frames.append(frame)
    finally:
        camera.stop()
    return camera, frames


@pytest.mark.parametrize("align", [True, False])
def test_a_recording_plays_back_in_millimetres_with_its_intrinsics(tmp_path, align):
    rendered = render_scene(Scene(hand=HandPose(position=(0.05, 0.0, 0.7), openness=1.0)),
                            rng=np.random.default_rng(0))
    raw = (rendered.depth_mm.astype(np.uint32) * 8).astype(np.uint16)    # SR305 units: 0.125 mm
    path = tmp_path / "sr305_like.db3"
    assert write_recording(str(path), [(raw, rendered.rgb)] * 15, KINECT_V1_DEPTH, 0.000125, 30) == 15
    camera, frames = _play(path, align_to_color=align)
    assert camera.depth_scale == pytest.approx(0.000125)
    assert len(frames) >= 8   # real-time playback drops what a busy machine does not take in time
    frame = frames[-1]
    assert frame.intrinsics == KINECT_V1_DEPTH and frame.rgb_intrinsics == KINECT_V1_DEPTH
    np.testing.assert_array_equal(frame.rgb, rendered.rgb)
    both = (frame.depth_mm > 0) & (rendered.depth_mm > 0)
    assert both.sum() > 0.95 * (rendered.depth_mm > 0).sum()     # alignment loses at most a border
    errors = np.abs(frame.depth_mm[both].astype(int) - rendered.depth_mm[both].astype(int))
    assert np.percentile(errors, 99) <= 1                         # [mm], identity extrinsics: depth stays put
    steps = np.diff([f.device_time for f in frames]) * 30   # the recorded 30 Hz, in frame periods
    np.testing.assert_allclose(steps, np.round(steps), atol=0.03)
    assert steps.min() >= 0.97


def test_no_camera_and_no_recording_are_one_line_errors(tmp_path):
    with pytest.raises(ConfigError, match="no such recording"):
        RealSense(RealSenseConfig(bag=str(tmp_path / "missing.bag")))
    if len(rs.context().query_devices()) == 0:
        with pytest.raises(HardwareError, match="no RealSense camera found") as err:
            RealSense(RealSenseConfig())
        assert "\n" not in str(err.value)


def test_recording_of_another_size_keeps_its_intrinsics(tmp_path):
    k = CameraIntrinsics(width=848, height=480, fx=421.0, fy=420.5, cx=424.2, cy=239.1)
    depth = np.full((480, 848), 4000, np.uint16)   # 4000 x 1 mm
    write_recording(str(tmp_path / "d435.db3"), [(depth, None)] * 4, k, 0.001, 30)
    _, frames = _play(tmp_path / "d435.db3", align_to_color=False)
    got = frames[-1].intrinsics
    assert (got.width, got.height) == (848, 480) and int(np.median(frames[-1].depth_mm)) == 4000
    np.testing.assert_allclose([got.fx, got.fy, got.cx, got.cy], [k.fx, k.fy, k.cx, k.cy], rtol=1e-6)  # float32


def test_a_bgr_colour_stream_is_published_as_rgb(tmp_path):
    rgb = np.zeros((480, 640, 3), np.uint8)
    rgb[..., 0] = 200   # red
    write_recording(str(tmp_path / "bgr.db3"), [(np.full((480, 640), 900, np.uint16), rgb)] * 4, KINECT_V1_DEPTH,
                    0.001, 30, color_format="bgr8")
    _, frames = _play(tmp_path / "bgr.db3")
    assert frames and np.array_equal(frames[-1].rgb, rgb)
