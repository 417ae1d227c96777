"""Depth of primitives by casting one ray per pixel from the camera centre (a z-buffer of exact surfaces).

Rays are d = ((u - cx)/fx, (v - cy)/fy, 1), so the ray parameter t of a hit is its depth z [m]. Each primitive
is cast only over the pixels of its projected bounding box.
"""
from typing import Optional, Tuple

import numpy as np

from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics
from jaco_hand_teleop.camera.primitives import AxisBox, Capsule, Ellipsoid, bounding_box

_NEAR = 0.01   # [m] nothing nearer than this is rendered
Window = Tuple[slice, slice]


class RayGrid:
    """Per-pixel ray slopes X = (u - cx)/fx, Y = (v - cy)/fy (float32, HxW) of one camera."""

    def __init__(self, intrinsics: CameraIntrinsics):
        self.intrinsics = intrinsics
        u = (np.arange(intrinsics.width, dtype=np.float32) - np.float32(intrinsics.cx)) / np.float32(intrinsics.fx)
        v = (np.arange(intrinsics.height, dtype=np.float32) - np.float32(intrinsics.cy)) / np.float32(intrinsics.fy)
        self.x, self.y = np.meshgrid(u, v)
        self.dd = self.x * self.x + self.y * self.y + np.float32(1.0)   # |d|^2

    def window(self, prim) -> Optional[Window]:
        """Rows and columns covering the primitive's projection, or None when it is out of view."""
        low, high = bounding_box(prim)
        if high[2] <= _NEAR:
            return None
        k = self.intrinsics
        if low[2] <= _NEAR:
            return slice(0, k.height), slice(0, k.width)
        xs, ys = (low[0], high[0]), (low[1], high[1])
        us = [k.fx * x / z + k.cx for x in xs for z in (low[2], high[2])]
        vs = [k.fy * y / z + k.cy for y in ys for z in (low[2], high[2])]
        u0, u1 = max(0, int(np.floor(min(us)))), min(k.width, int(np.ceil(max(us))) + 1)
        v0, v1 = max(0, int(np.floor(min(vs)))), min(k.height, int(np.ceil(max(vs))) + 1)
        if u0 >= u1 or v0 >= v1:
            return None
        return slice(v0, v1), slice(u0, u1)


def _nearest_root(a, b, c):
    """Smaller root t of a t^2 - 2 b t + c = 0 (NaN where there is none)."""
    h = b * b - a * c
    with np.errstate(invalid="ignore"):
        return (b - np.sqrt(h)) / a


def _sphere(x, y, dd, centre, radius) -> np.ndarray:
    cx, cy, cz = (np.float32(c) for c in centre)
    b = x * cx + y * cy + cz
    return _nearest_root(dd, b, np.float32(centre @ centre - radius * radius))


def cast(grid: RayGrid, prim, win: Window) -> np.ndarray:
    """Depth [m] of the primitive's first hit for every pixel of ``win`` (NaN or inf = missed)."""
    x, y, dd = grid.x[win], grid.y[win], grid.dd[win]
    if isinstance(prim, Capsule):
        return _capsule(x, y, dd, prim)
    if isinstance(prim, Ellipsoid):
        return _ellipsoid(x, y, prim)
    if isinstance(prim, AxisBox):
        return _box(x, y, prim)
    raise TypeError(f"cannot render {type(prim).__name__}; known primitives: Capsule, Ellipsoid, AxisBox")


def _capsule(x, y, dd, cap: Capsule) -> np.ndarray:
    p0, p1 = np.asarray(cap.p0, float), np.asarray(cap.p1, float)
    axis = p1 - p0
    length = float(np.linalg.norm(axis))
    t = np.fmin(_sphere(x, y, dd, p0, cap.radius), _sphere(x, y, dd, p1, cap.radius))
    if length < 1e-9:
        return t
    w = axis / length
    dw = x * np.float32(w[0]) + y * np.float32(w[1]) + np.float32(w[2])        # d . w
    dp = x * np.float32(p0[0]) + y * np.float32(p0[1]) + np.float32(p0[2])     # d . p0
    pw = float(p0 @ w)
    a = dd - dw * dw
    b = dp - dw * np.float32(pw)
    c = np.float32(p0 @ p0 - pw * pw - cap.radius ** 2)
    with np.errstate(divide="ignore", invalid="ignore"):
        tc = _nearest_root(a, b, c)
        s = tc * dw - np.float32(pw)                 # position of the hit along the axis [m]
        tc = np.where((s >= 0) & (s <= length), tc, np.nan)
    return np.fmin(t, tc)


def _ellipsoid(x, y, ell: Ellipsoid) -> np.ndarray:
    m = (ell.rotation / ell.semi_axes).T            # camera -> unit-sphere coordinates (S^-1 R^T)
    c = m @ np.asarray(ell.centre, float)
    d = [x * np.float32(m[i, 0]) + y * np.float32(m[i, 1]) + np.float32(m[i, 2]) for i in range(3)]
    a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
    b = d[0] * np.float32(c[0]) + d[1] * np.float32(c[1]) + d[2] * np.float32(c[2])
    return _nearest_root(a, b, np.float32(c @ c - 1.0))


def _box(x, y, box: AxisBox) -> np.ndarray:
    lo = np.asarray(box.centre, float) - box.half_size
    hi = np.asarray(box.centre, float) + box.half_size
    with np.errstate(divide="ignore", invalid="ignore"):
        tx0, tx1 = np.float32(lo[0]) / x, np.float32(hi[0]) / x
        ty0, ty1 = np.float32(lo[1]) / y, np.float32(hi[1]) / y
    t_in = np.fmax(np.fmax(np.fmin(tx0, tx1), np.fmin(ty0, ty1)), np.float32(lo[2]))
    t_out = np.fmin(np.fmin(np.fmax(tx0, tx1), np.fmax(ty0, ty1)), np.float32(hi[2]))
    inside_x = (x != 0) | ((lo[0] <= 0) & (hi[0] >= 0))
    inside_y = (y != 0) | ((lo[1] <= 0) & (hi[1] >= 0))
    return np.where((t_in <= t_out) & (t_in > _NEAR) & inside_x & inside_y, t_in, np.inf)
