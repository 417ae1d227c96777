"""Render a Scene to a Kinect-like depth image [mm], an RGB image registered to it, and the hand's ground truth.

The room (walls, floor, furniture) is cast once per camera and room and cached; the body and hand primitives
are cast over their projected bounding boxes only, which keeps a 640x480 frame at a few milliseconds.
"""
import functools
from dataclasses import dataclass
from typing import Optional, Tuple

import cv2
import numpy as np

from jaco_hand_teleop.camera.hand_scene import Scene, body_primitives
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH, CameraIntrinsics
from jaco_hand_teleop.camera.kinect_noise import KinectNoise, apply_kinect_noise
from jaco_hand_teleop.camera.primitives import AxisBox, Part
from jaco_hand_teleop.camera.ray_casting import RayGrid, cast
from jaco_hand_teleop.hand_observation import HandObservation

# Albedo of each Part (RGB, 0..255), indexed by Part value.
PART_COLOURS = np.array([
    (0, 0, 0),          # NOTHING
    (226, 176, 144),    # PALM
    (220, 168, 136),    # FINGER
    (214, 162, 130),    # THUMB
    (212, 160, 128),    # FOREARM
    (70, 96, 150),      # UPPER_ARM (sleeve)
    (60, 88, 140),      # TORSO (shirt)
    (206, 156, 124),    # HEAD
    (120, 86, 60),      # FURNITURE
    (205, 205, 192),    # WALL
    (150, 118, 84),     # FLOOR
], dtype=np.uint8)

_ALBEDO_LUT = np.zeros((1, 256, 3), np.uint8)
_ALBEDO_LUT[0, :len(PART_COLOURS)] = PART_COLOURS


@dataclass(frozen=True)
class RenderedFrame:
    """One synthetic camera frame.

    ``depth_mm`` uint16 HxW [mm], 0 = no reading; ``rgb`` uint8 HxWx3 registered to the depth image (None when
    not asked for); ``truth`` the hand's ground truth (stamp 0); ``depth_m`` float32 HxW exact depth [m]
    (inf = nothing); ``labels`` uint8 HxW, the Part each pixel shows."""

    depth_mm: np.ndarray
    rgb: Optional[np.ndarray]
    truth: HandObservation
    depth_m: np.ndarray
    labels: np.ndarray


@functools.lru_cache(maxsize=4)
def _ray_grid(intrinsics: CameraIntrinsics) -> RayGrid:
    return RayGrid(intrinsics)


@functools.lru_cache(maxsize=8)
def _room(intrinsics: CameraIntrinsics, room: bool, wall: float, floor: float, side: float,
          boxes: Tuple[AxisBox, ...]) -> Tuple[np.ndarray, np.ndarray]:
    """Exact depth [m] and labels of the empty room (read-only arrays; callers copy)."""
    grid = _ray_grid(intrinsics)
    depth = np.full(grid.x.shape, np.inf, np.float32)
    labels = np.zeros(grid.x.shape, np.uint8)
    if room:
        with np.errstate(divide="ignore"):
            floor_z = np.where(grid.y > 0, np.float32(floor) / grid.y, np.inf)
            side_z = np.where(grid.x != 0, np.float32(side) / np.abs(grid.x), np.inf)
        depth[:] = wall
        labels[:] = Part.WALL
        for z, part in ((side_z, Part.WALL), (floor_z, Part.FLOOR)):
            nearer = z < depth
            depth[nearer] = z[nearer]
            labels[nearer] = part
    for box in boxes:
        win = grid.window(box)
        if win is not None:
            _draw(depth, labels, cast(grid, box, win), win, box.part)
    depth.flags.writeable = False
    labels.flags.writeable = False
    return depth, labels


def _draw(depth: np.ndarray, labels: np.ndarray, z: np.ndarray, win, part: Part) -> None:
    """z-buffer ``z`` [m] of one primitive into ``depth``/``labels`` over ``win``."""
    d = depth[win]
    nearer = (z < d) & (z > 0.01)
    d[nearer] = z[nearer]
    labels[win][nearer] = part


def _shade(depth: np.ndarray, labels: np.ndarray, fx: float) -> np.ndarray:
    """RGB image: albedo of each part times a headlight Lambert term from the depth image's slope."""
    z = np.where(np.isfinite(depth), depth, np.float32(10.0))
    scale = np.float32(fx / 8.0)
    gx = cv2.Sobel(z, cv2.CV_32F, 1, 0, ksize=3) * scale / z
    gy = cv2.Sobel(z, cv2.CV_32F, 0, 1, ksize=3) * scale / z
    light = (np.float32(0.35 * 255) + np.float32(0.65 * 255) / np.sqrt(np.float32(1.0) + gx * gx + gy * gy))
    light8 = light.astype(np.uint8)
    albedo = cv2.LUT(cv2.merge([labels, labels, labels]), _ALBEDO_LUT)
    return cv2.multiply(albedo, cv2.merge([light8, light8, light8]), scale=1.0 / 255.0)


def _truth(scene: Scene, intrinsics: CameraIntrinsics, noise: KinectNoise) -> HandObservation:
    """Ground truth: present when the palm centre projects into the image within the sensor's range."""
    hand = scene.hand
    if hand is None or hand.position[2] <= 0:
        return HandObservation.absent(0.0)
    u, v = intrinsics.project(np.asarray(hand.position, float))
    inside = 0 <= u <= intrinsics.width - 1 and 0 <= v <= intrinsics.height - 1
    in_range = noise.min_range <= hand.position[2] <= noise.max_range
    if not (inside and in_range):
        return HandObservation.absent(0.0)
    return HandObservation(stamp=0.0, present=True, position=np.array(hand.position, float),
                           orientation=np.array(hand.orientation, float), orientation_confidence=1.0,
                           is_open=hand.is_open, open_confidence=1.0, confidence=1.0,
                           u=int(round(u)), v=int(round(v)))


def render_scene(scene: Scene, intrinsics: CameraIntrinsics = KINECT_V1_DEPTH,
                 rng: Optional[np.random.Generator] = None, noise: bool = True, with_rgb: bool = True,
                 noise_model: KinectNoise = KinectNoise()) -> RenderedFrame:
    """Render ``scene`` as the camera ``intrinsics`` sees it. ``noise`` applies the Kinect sensor model with
    ``rng`` (default: a fresh unseeded generator); without it depth_mm is the exact depth rounded to mm, still
    limited to the sensor's range."""
    grid = _ray_grid(intrinsics)
    room_depth, room_labels = _room(intrinsics, scene.room, scene.wall_distance, scene.floor_height,
                                    scene.side_wall_x, scene.furniture_boxes if scene.furniture else ())
    depth, labels = room_depth.copy(), room_labels.copy()
    for prim in body_primitives(scene):
        win = grid.window(prim)
        if win is not None:
            _draw(depth, labels, cast(grid, prim, win), win, prim.part)
    if noise:
        depth_mm = apply_kinect_noise(depth, intrinsics.fx, rng if rng is not None else np.random.default_rng(),
                                      noise_model)
    else:
        in_range = (depth >= noise_model.min_range) & (depth <= noise_model.max_range)
        depth_mm = np.where(in_range, np.rint(depth * 1000.0), 0).astype(np.uint16)
    rgb = _shade(depth, labels, intrinsics.fx) if with_rgb else None
    return RenderedFrame(depth_mm=depth_mm, rgb=rgb, truth=_truth(scene, intrinsics, noise_model),
                         depth_m=depth, labels=labels)
