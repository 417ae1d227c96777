"""The synthetic world seen by a camera rolled about its optical axis by quarter turns (the arm then enters the
image from the left, the top or the right instead of from below), through any sensor model.

Exact: the scene is rendered by an upright camera whose image is the rolled camera's turned by 90 deg steps
(np.rot90, a permutation of pixels and rays), then the sensor model runs on the rolled image, so the Kinect's
projector shadow and a stereo camera's occlusion band stay to the left of edges as the rolled camera sees them."""
from dataclasses import replace
from typing import Optional, Union

import numpy as np
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.camera.hand_scene import Scene
from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics
from jaco_hand_teleop.camera.kinect_noise import KinectNoise, apply_kinect_noise
from jaco_hand_teleop.camera.renderer import RenderedFrame, render_scene
from jaco_hand_teleop.camera.stereo_noise import ActiveStereoNoise, apply_stereo_noise

SensorModel = Union[KinectNoise, ActiveStereoNoise]


def upright_intrinsics(intrinsics: CameraIntrinsics, quarter_turns: int) -> CameraIntrinsics:
    """The upright camera whose image, turned by np.rot90(image, ``quarter_turns``), is ``intrinsics``' image."""
    k = quarter_turns % 4
    w, h, fx, fy, cx, cy = (intrinsics.width, intrinsics.height, intrinsics.fx, intrinsics.fy, intrinsics.cx,
                            intrinsics.cy)
    if k == 0:
        return intrinsics
    if k == 1:
        return CameraIntrinsics(width=h, height=w, fx=fy, fy=fx, cx=h - 1 - cy, cy=cx)
    if k == 2:
        return CameraIntrinsics(width=w, height=h, fx=fx, fy=fy, cx=w - 1 - cx, cy=h - 1 - cy)
    return CameraIntrinsics(width=h, height=w, fx=fy, fy=fx, cx=cy, cy=w - 1 - cx)


def roll_rotation(quarter_turns: int) -> np.ndarray:
    """3x3 rotation taking points [m] from the upright camera's optical frame to the rolled camera's."""
    k = quarter_turns % 4
    c, s = [(1, 0), (0, -1), (-1, 0), (0, 1)][k]
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def render_rolled(scene: Scene, intrinsics: CameraIntrinsics, quarter_turns: int,
                  rng: Optional[np.random.Generator], sensor: SensorModel = KinectNoise()) -> RenderedFrame:
    """``scene`` (built for the upright camera, see :func:`upright_intrinsics`) as the rolled camera
    ``intrinsics`` sees it through ``sensor`` (noise drawn with ``rng``); no RGB. Truth in the rolled frame."""
    upright = upright_intrinsics(intrinsics, quarter_turns)
    frame = render_scene(scene, upright, rng, noise=False, with_rgb=False, noise_model=KinectNoise(
        min_range=sensor.min_range, max_range=sensor.max_range))
    k = quarter_turns % 4
    inverse_depth = np.ascontiguousarray(np.rot90(frame.inverse_depth, k))
    labels = np.ascontiguousarray(np.rot90(frame.labels, k))
    rng = rng if rng is not None else np.random.default_rng()
    if isinstance(sensor, KinectNoise):
        depth_mm = apply_kinect_noise(inverse_depth, intrinsics.fx, rng, sensor)
    else:
        depth_mm = apply_stereo_noise(inverse_depth, intrinsics.fx, rng, sensor)
    truth = frame.truth
    if truth.present:
        rotation = roll_rotation(k)
        position = rotation @ truth.position
        orientation = (Rotation.from_matrix(rotation) * Rotation.from_quat(truth.orientation)).as_quat()
        u, v = intrinsics.project(position)
        truth = replace(truth, position=position, orientation=orientation, u=int(round(u)), v=int(round(v)))
    return RenderedFrame(depth_mm=depth_mm, rgb=None, truth=truth, inverse_depth=inverse_depth, labels=labels)
