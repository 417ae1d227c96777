"""Render a Scene to a Kinect-like depth image [mm], an RGB image registered to it, and the hand's ground truth.

The room (walls, floor, furniture) is cast, shaded and shadowed once per camera and room and cached; the body
and hand primitives are cast over their projected bounding boxes only, and shading and projector shadows are
recomputed only in the image region the body covers. A z-buffer of inverse depth [1/m] (0 = nothing) is used
throughout: it is what the Kinect's disparity measures.
"""
import functools
from dataclasses import dataclass
from typing import Optional, Tuple

import cv2
import numpy as np

from jaco_hand_teleop.camera.hand_scene import Scene, body_primitives
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH, CameraIntrinsics
from jaco_hand_teleop.camera.kinect_noise import (BASELINE, KinectNoise, apply_kinect_noise, depth_edges,
                                                  min_from_right, projector_columns, shadowed)
from jaco_hand_teleop.camera.primitives import AxisBox, Part
from jaco_hand_teleop.camera.ray_casting import RayGrid, draw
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
    not asked for); ``truth`` the hand's ground truth (stamp 0); ``inverse_depth`` float32 HxW exact 1/depth
    [1/m] (0 = nothing); ``labels`` uint8 HxW, the Part each pixel shows."""

    depth_mm: np.ndarray
    rgb: Optional[np.ndarray]
    truth: HandObservation
    inverse_depth: np.ndarray
    labels: np.ndarray

    @property
    def depth_m(self) -> np.ndarray:
        """Exact depth [m] (float32 HxW, inf = nothing)."""
        with np.errstate(divide="ignore"):
            return np.float32(1.0) / self.inverse_depth


@dataclass(frozen=True)
class _RoomLayer:
    inverse_depth: np.ndarray
    labels: np.ndarray
    rgb: np.ndarray
    proj_min: np.ndarray    # running minimum of the projector column from the right [px]
    shadow: np.ndarray
    edges: np.ndarray       # depth_edges with the default KinectNoise.edge_jump


@functools.lru_cache(maxsize=4)
def _ray_grid(intrinsics: CameraIntrinsics) -> RayGrid:
    return RayGrid(intrinsics)


def _shade(inv: np.ndarray, labels: np.ndarray, fx: float) -> np.ndarray:
    """RGB: albedo of each part times a headlight Lambert term from the depth slope (3x3 Sobel)."""
    with np.errstate(divide="ignore"):
        z = np.where(inv > 0, np.float32(1.0) / inv, np.float32(10.0))
    scale = np.float32(fx / 8.0)
    gx = cv2.Sobel(z, cv2.CV_32F, 1, 0, ksize=3) * scale * inv
    gy = cv2.Sobel(z, cv2.CV_32F, 0, 1, ksize=3) * scale * inv
    light8 = (np.float32(0.35 * 255) + np.float32(0.65 * 255) / np.sqrt(1.0 + gx * gx + gy * gy)).astype(np.uint8)
    albedo = cv2.LUT(cv2.merge([labels, labels, labels]), _ALBEDO_LUT)
    return cv2.multiply(albedo, cv2.merge([light8, light8, light8]), scale=1.0 / 255.0)


@functools.lru_cache(maxsize=8)
def _room(intrinsics: CameraIntrinsics, room: bool, wall: float, floor: float, side: float,
          boxes: Tuple[AxisBox, ...]) -> _RoomLayer:
    """The empty room, fully rendered (read-only arrays; callers copy)."""
    grid = _ray_grid(intrinsics)
    inv = np.zeros(grid.x.shape, np.float32)
    labels = np.zeros(grid.x.shape, np.uint8)
    if room:
        inv[:] = 1.0 / wall
        labels[:] = Part.WALL
        for inv_plane, part in ((np.abs(grid.x) / np.float32(side), Part.WALL),
                                (np.maximum(grid.y, 0) / np.float32(floor), Part.FLOOR)):
            nearer = inv_plane > inv
            inv[nearer] = inv_plane[nearer]
            labels[nearer] = part
    for box in boxes:
        draw(grid, box, inv, labels)
    proj_u = projector_columns(inv, intrinsics.fx)
    proj_min = min_from_right(proj_u)
    layer = _RoomLayer(inv, labels, _shade(inv, labels, intrinsics.fx), proj_min, shadowed(proj_u, proj_min),
                       depth_edges(inv, KinectNoise.edge_jump))
    for array in (layer.inverse_depth, layer.labels, layer.rgb, layer.proj_min, layer.shadow, layer.edges):
        array.flags.writeable = False
    return layer


def _body_shadow(room: _RoomLayer, inv: np.ndarray, fx: float, rows: slice, cols: slice) -> np.ndarray:
    """Projector shadow of the whole frame, recomputed only where the body in ``rows`` x ``cols`` changes it:
    its own pixels and a band to its left as wide as the largest disparity it adds."""
    shadow = room.shadow.copy()
    width = inv.shape[1]
    reach = int(np.ceil(fx * BASELINE * float(inv[rows, cols].max()))) + 1
    left = max(0, cols.start - reach)
    proj_u = projector_columns(inv[rows, left:cols.stop], fx, left)
    right = room.proj_min[rows, cols.stop] if cols.stop < width else None
    shadow[rows, left:cols.stop] = shadowed(proj_u, min_from_right(proj_u, right))
    return shadow


def _grown(rows: slice, cols: slice, margin: int, shape) -> Tuple[slice, slice]:
    return (slice(max(0, rows.start - margin), min(shape[0], rows.stop + margin)),
            slice(max(0, cols.start - margin), min(shape[1], cols.stop + margin)))


def _inner(outer: Tuple[slice, slice], inner: Tuple[slice, slice]) -> Tuple[slice, slice]:
    """``inner`` as a window into the array cut out by ``outer``."""
    return tuple(slice(i.start - o.start, i.stop - o.start) for o, i in zip(outer, inner))


def _update_3x3(whole: np.ndarray, body: Optional[Tuple[slice, slice]], op) -> np.ndarray:
    """``whole`` (a cached result of the 3x3 filter ``op`` over the room) with the pixels the body can change
    (its region and a 1 px ring) recomputed; ``op`` runs on a 2 px margin so that ring sees full neighbourhoods."""
    if body is None:
        return whole
    out = whole.copy()
    ring = _grown(*body, 1, whole.shape)
    outer = _grown(*body, 2, whole.shape)
    out[ring] = op(outer)[_inner(outer, ring)]
    return out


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
    room = _room(intrinsics, scene.room, scene.wall_distance, scene.floor_height, scene.side_wall_x,
                 scene.furniture_boxes if scene.furniture else ())
    inv, labels = room.inverse_depth.copy(), room.labels.copy()
    r0, r1, c0, c1 = intrinsics.height, 0, intrinsics.width, 0   # the region the body covers
    for prim in body_primitives(scene):
        win = draw(grid, prim, inv, labels)
        if win is not None:
            r0, r1 = min(r0, win[0].start), max(r1, win[0].stop)
            c0, c1 = min(c0, win[1].start), max(c1, win[1].stop)
    body = (slice(r0, r1), slice(c0, c1)) if r0 < r1 else None
    if noise:
        shadow = edges = None
        if noise_model.projector_shadow:
            shadow = room.shadow if body is None else _body_shadow(room, inv, intrinsics.fx, *body)
        if noise_model.edge_hole_probability > 0 and noise_model.edge_jump == KinectNoise.edge_jump:
            edges = _update_3x3(room.edges, body, lambda win: depth_edges(inv[win], noise_model.edge_jump))
        depth_mm = apply_kinect_noise(inv, intrinsics.fx, rng if rng is not None else np.random.default_rng(),
                                      noise_model, shadow, edges)
    else:
        in_range = (inv >= 1.0 / noise_model.max_range) & (inv <= 1.0 / noise_model.min_range)
        with np.errstate(divide="ignore"):
            depth_mm = np.where(in_range, np.rint(1000.0 / inv), 0).astype(np.uint16)
    rgb = None
    if with_rgb:
        rgb = _update_3x3(room.rgb, body, lambda win: _shade(inv[win], labels[win], intrinsics.fx))
    return RenderedFrame(depth_mm=depth_mm, rgb=rgb, truth=_truth(scene, intrinsics, noise_model),
                         inverse_depth=inv, labels=labels)
