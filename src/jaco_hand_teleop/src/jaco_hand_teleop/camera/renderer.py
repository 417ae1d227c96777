"""Render a Scene to a Kinect-like depth image [mm], an RGB image registered to it, and the hand's ground truth.

Layers, each cached: the room (walls, floor, furniture: cast, shaded and shadowed once per camera and room), the
person's torso and head over it when the body stands still (Scene.body_anchor, or no hand), then the hand and
arm (or the whole person, when the body follows the hand). Primitives are cast over
their projected bounding boxes only; shading, projector shadow and edges are recomputed only in the image region
a layer's primitives cover. While the scene stays the same (a still hand) only the sensor noise is drawn anew.
A z-buffer of inverse depth [1/m] (0 = nothing) is used throughout: it is what the Kinect's disparity measures.
"""
import functools
from dataclasses import dataclass
from typing import Optional, Tuple

import cv2
import numpy as np

from jaco_hand_teleop.camera.hand_scene import (Scene, body_primitives, limb_primitives, person_primitives,
                                                torso_centre)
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


def _sobel(z: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """3x3 Sobel derivatives along x and y (cv2.Sobel's kernels and reflected border) from elementwise operations
    only, so that a pixel's value does not depend on the size of the array it is computed in (cv2.Sobel's does,
    in its last bits, which the shading's rounding can turn into a different colour)."""
    p = cv2.copyMakeBorder(z, 1, 1, 1, 1, cv2.BORDER_REFLECT_101)
    dx, dy = p[:, 2:] - p[:, :-2], p[2:] - p[:-2]
    return dx[:-2] + 2 * dx[1:-1] + dx[2:], dy[:, :-2] + 2 * dy[:, 1:-1] + dy[:, 2:]


def _shade(inv: np.ndarray, labels: np.ndarray, fx: float) -> np.ndarray:
    """RGB: albedo of each part times a headlight Lambert term from the depth slope (3x3 Sobel)."""
    with np.errstate(divide="ignore"):
        z = np.where(inv > 0, np.float32(1.0) / inv, np.float32(10.0))
    scale = np.float32(fx / 8.0)
    sx, sy = _sobel(z)
    gx, gy = sx * scale * inv, sy * scale * inv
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


def _body_shadow(base, inv: np.ndarray, fx: float, rows: slice, cols: slice) -> np.ndarray:
    """Projector shadow of the whole frame: ``base``'s (a layer) recomputed only where what was cast over it in
    ``rows`` x ``cols`` changes it: those pixels and a band to their left as wide as the largest disparity there
    (nearer surfaces only ever add shadow)."""
    shadow = base.shadow.copy()
    width = inv.shape[1]
    reach = int(np.ceil(fx * BASELINE * float(inv[rows, cols].max()))) + 1
    left = max(0, cols.start - reach)
    proj_u = projector_columns(inv[rows, left:cols.stop], fx, left)
    right = base.proj_min[rows, cols.stop] if cols.stop < width else None
    shadow[rows, left:cols.stop] = shadowed(proj_u, min_from_right(proj_u, right))
    return shadow


def _grown(rows: slice, cols: slice, margin: int, shape) -> Tuple[slice, slice]:
    return (slice(max(0, rows.start - margin), min(shape[0], rows.stop + margin)),
            slice(max(0, cols.start - margin), min(shape[1], cols.stop + margin)))


def _inner(outer: Tuple[slice, slice], inner: Tuple[slice, slice]) -> Tuple[slice, slice]:
    """``inner`` as a window into the array cut out by ``outer``."""
    return tuple(slice(i.start - o.start, i.stop - o.start) for o, i in zip(outer, inner))


def _update_3x3(whole: np.ndarray, body: Optional[Tuple[slice, slice]], op) -> np.ndarray:
    """``whole`` (a 3x3 filter ``op`` of a base layer) with the pixels that ``body`` (the region cast over the base
    layer) can change, the region and a 1 px ring, recomputed; ``op`` runs on a 2 px margin so that ring sees full neighbourhoods."""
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


class _Geometry:
    """A layer: ``base`` (the room, or a room with a person in it) with ``prims`` cast over it. Exact inverse
    depth and labels (read-only), the region the primitives cover, and what the sensor model and the RGB image
    derive from them, each computed once on first use, looking only at that region where it can."""

    def __init__(self, base, prims, intrinsics: CameraIntrinsics):
        grid = _ray_grid(intrinsics)
        self.fx, self.base = intrinsics.fx, base
        self.inverse_depth, self.labels = base.inverse_depth.copy(), base.labels.copy()
        r0, r1, c0, c1 = intrinsics.height, 0, intrinsics.width, 0
        for prim in prims:
            win = draw(grid, prim, self.inverse_depth, self.labels)
            if win is not None:
                r0, r1 = min(r0, win[0].start), max(r1, win[0].stop)
                c0, c1 = min(c0, win[1].start), max(c1, win[1].stop)
        self.region = (slice(r0, r1), slice(c0, c1)) if r0 < r1 else None
        self.inverse_depth.flags.writeable = False
        self.labels.flags.writeable = False

    @functools.cached_property
    def shadow(self) -> np.ndarray:
        if self.region is None:
            return self.base.shadow
        return _body_shadow(self.base, self.inverse_depth, self.fx, *self.region)

    @functools.cached_property
    def proj_min(self) -> np.ndarray:
        """Running minimum of the projector column from the right [px] (for a layer on top of this one)."""
        if self.region is None:
            return self.base.proj_min
        rows, stop = self.region[0], self.region[1].stop
        proj_min = self.base.proj_min.copy()
        right = self.base.proj_min[rows, stop] if stop < proj_min.shape[1] else None
        proj_min[rows, :stop] = min_from_right(projector_columns(self.inverse_depth[rows, :stop], self.fx), right)
        return proj_min

    @functools.cached_property
    def edges(self) -> np.ndarray:
        """depth_edges with the default KinectNoise.edge_jump."""
        return _update_3x3(self.base.edges, self.region,
                           lambda win: depth_edges(self.inverse_depth[win], KinectNoise.edge_jump))

    @functools.cached_property
    def rgb(self) -> np.ndarray:
        rgb = _update_3x3(self.base.rgb, self.region,
                          lambda win: _shade(self.inverse_depth[win], self.labels[win], self.fx))
        rgb.flags.writeable = False
        return rgb


@functools.lru_cache(maxsize=4)
def _person(intrinsics: CameraIntrinsics, room_key: tuple, centre: Tuple[float, float, float], torso: bool,
            head: bool) -> _Geometry:
    """The room with the person's torso and head in it (cached: a person mostly stands still)."""
    return _Geometry(_room(intrinsics, *room_key), person_primitives(centre, torso, head), intrinsics)


def _frame_geometry(scene: Scene, intrinsics: CameraIntrinsics) -> _Geometry:
    room_key = (scene.room, scene.wall_distance, scene.floor_height, scene.side_wall_x,
                scene.furniture_boxes if scene.furniture else ())
    if scene.hand is not None and scene.body_anchor is None:   # the body moves with the hand: one layer
        return _Geometry(_room(intrinsics, *room_key), body_primitives(scene), intrinsics)
    person = _person(intrinsics, room_key, torso_centre(scene), scene.torso, scene.head)
    return _Geometry(person, limb_primitives(scene), intrinsics)


@functools.lru_cache(maxsize=2)
def _cached_geometry(scene: Scene, intrinsics: CameraIntrinsics) -> _Geometry:
    return _frame_geometry(scene, intrinsics)


def _geometry(scene: Scene, intrinsics: CameraIntrinsics) -> _Geometry:
    """The scene's geometry, reused while the scene stays the same (a still hand: only the noise changes)."""
    try:
        return _cached_geometry(scene, intrinsics)
    except TypeError:   # a scene holding arrays instead of tuples is not hashable: render it afresh
        return _frame_geometry(scene, intrinsics)


def render_scene(scene: Scene, intrinsics: CameraIntrinsics = KINECT_V1_DEPTH,
                 rng: Optional[np.random.Generator] = None, noise: bool = True, with_rgb: bool = True,
                 noise_model: KinectNoise = KinectNoise()) -> RenderedFrame:
    """Render ``scene`` as the camera ``intrinsics`` sees it. ``noise`` applies the Kinect sensor model with
    ``rng`` (default: a fresh unseeded generator); without it depth_mm is the exact depth rounded to mm, still
    limited to the sensor's range. The frame's rgb, inverse_depth and labels are read-only (shared while the
    scene does not change); depth_mm is the caller's."""
    geo = _geometry(scene, intrinsics)
    inv = geo.inverse_depth
    if noise:
        shadow = geo.shadow if noise_model.projector_shadow else None
        edges = geo.edges if noise_model.edge_jump == KinectNoise.edge_jump else None
        depth_mm = apply_kinect_noise(inv, intrinsics.fx, rng if rng is not None else np.random.default_rng(),
                                      noise_model, shadow, edges)
    else:
        in_range = (inv >= 1.0 / noise_model.max_range) & (inv <= 1.0 / noise_model.min_range)
        with np.errstate(divide="ignore"):
            depth_mm = np.where(in_range, np.rint(1000.0 / inv), 0).astype(np.uint16)
    return RenderedFrame(depth_mm=depth_mm, rgb=geo.rgb if with_rgb else None,
                         truth=_truth(scene, intrinsics, noise_model), inverse_depth=inv, labels=geo.labels)
