"""Depth of primitives by casting one ray per pixel from the camera centre, z-buffered in inverse depth.

Rays are d = ((u - cx)/fx, (v - cy)/fy, 1), so the ray parameter t of a hit is its depth z [m]. Each primitive
is cast only over the pixels of its projected bounding box (a capsule or an elliptic frustum: its side and each
end cap apart).
"""
import math
from typing import Optional, Tuple

import cv2
import numpy as np

from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics
from jaco_hand_teleop.camera.primitives import AxisBox, Capsule, Ellipsoid, EllipticFrustum, bounding_box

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
        low, high = (corner.tolist() for corner in bounding_box(prim))
        if high[2] <= _NEAR:
            return None
        k = self.intrinsics
        if low[2] <= _NEAR:
            return slice(0, k.height), slice(0, k.width)
        inv_near, inv_far = 1.0 / low[2], 1.0 / high[2]
        us = (low[0] * inv_near, low[0] * inv_far, high[0] * inv_near, high[0] * inv_far)
        vs = (low[1] * inv_near, low[1] * inv_far, high[1] * inv_near, high[1] * inv_far)
        u0, u1 = max(0, math.floor(k.fx * min(us) + k.cx)), min(k.width, math.ceil(k.fx * max(us) + k.cx) + 1)
        v0, v1 = max(0, math.floor(k.fy * min(vs) + k.cy)), min(k.height, math.ceil(k.fy * max(vs) + k.cy) + 1)
        if u0 >= u1 or v0 >= v1:
            return None
        return slice(v0, v1), slice(u0, u1)


def _lin(x: np.ndarray, y: np.ndarray, a: float, b: float, c: float) -> np.ndarray:
    """a x + b y + c, elementwise (OpenCV: several times faster than numpy on image windows)."""
    return cv2.addWeighted(x, float(a), y, float(b), float(c))


def _nearest_root(a: np.ndarray, b: np.ndarray, c) -> np.ndarray:
    """Smaller root t of a t^2 - 2 b t + c = 0 (NaN where there is none); ``c`` an array or a number."""
    if np.isscalar(c):
        h = cv2.addWeighted(cv2.multiply(b, b), 1.0, a, -float(c), 0.0)
    else:
        h = cv2.subtract(cv2.multiply(b, b), cv2.multiply(a, c))
    return cv2.divide(cv2.subtract(b, cv2.sqrt(h)), a)


def _union(a: Optional[Window], b: Optional[Window]) -> Optional[Window]:
    if a is None or b is None:
        return a or b
    return (slice(min(a[0].start, b[0].start), max(a[0].stop, b[0].stop)),
            slice(min(a[1].start, b[1].start), max(a[1].stop, b[1].stop)))


def _zbuffer(inv: np.ndarray, labels: np.ndarray, depth: np.ndarray, win: Window, part: int) -> None:
    """Write ``depth`` [m] over ``win`` into the inverse-depth buffer ``inv`` [1/m] and ``labels`` where nearer."""
    inv_new = cv2.divide(1.0, depth)
    nearer = (inv_new > inv[win]) & (inv_new < np.float32(1.0 / _NEAR))
    np.copyto(inv[win], inv_new, where=nearer)
    np.putmask(labels[win], nearer, part)


def draw(grid: RayGrid, prim, inv: np.ndarray, labels: np.ndarray) -> Optional[Window]:
    """z-buffer ``prim`` into ``inv`` [1/m] (0 = nothing) and ``labels`` (its Part); returns the window of
    pixels it was cast over, or None when it is out of view."""
    with np.errstate(divide="ignore", invalid="ignore"):   # misses are NaN or inf by design
        return _draw(grid, prim, inv, labels)


def _draw(grid: RayGrid, prim, inv: np.ndarray, labels: np.ndarray) -> Optional[Window]:
    if isinstance(prim, Capsule):
        win = None
        for centre in ((prim.p0, prim.p1) if prim.start_cap else (prim.p1,)):
            cap = Capsule(centre, centre, prim.radius, prim.part)
            cap_win = grid.window(cap)
            if cap_win is not None:
                _zbuffer(inv, labels, _sphere(grid, cap_win, np.asarray(centre, float), prim.radius), cap_win,
                         prim.part)
                win = _union(win, cap_win)
        if np.linalg.norm(np.subtract(prim.p1, prim.p0)) < 1e-9:
            return win
        cyl_win = grid.window(prim)
        if cyl_win is not None:
            _zbuffer(inv, labels, _cylinder(grid, cyl_win, prim), cyl_win, prim.part)
        return _union(win, cyl_win)
    if isinstance(prim, EllipticFrustum):
        win = None
        for cap in prim.end_caps():
            win = _union(win, _draw(grid, cap, inv, labels))
        side_win = grid.window(prim)
        if side_win is not None:
            _zbuffer(inv, labels, _frustum_side(grid, side_win, prim), side_win, prim.part)
        return _union(win, side_win)
    win = grid.window(prim)
    if win is None:
        return None
    if isinstance(prim, Ellipsoid):
        depth = _ellipsoid(grid.x[win], grid.y[win], prim)
    elif isinstance(prim, AxisBox):
        depth = _box(grid.x[win], grid.y[win], prim)
    else:
        raise TypeError(f"cannot render {type(prim).__name__}; known primitives: Capsule, EllipticFrustum, "
                        "Ellipsoid, AxisBox")
    _zbuffer(inv, labels, depth, win, prim.part)
    return win


def _sphere(grid: RayGrid, win: Window, centre: np.ndarray, radius: float) -> np.ndarray:
    b = _lin(grid.x[win], grid.y[win], centre[0], centre[1], centre[2])
    return _nearest_root(grid.dd[win], b, centre @ centre - radius * radius)


def _cylinder(grid: RayGrid, win: Window, cap: Capsule) -> np.ndarray:
    """Depth [m] of the capsule's side (the cylinder between its end caps)."""
    x, y, dd = grid.x[win], grid.y[win], grid.dd[win]
    p0, p1 = np.asarray(cap.p0, float), np.asarray(cap.p1, float)
    length = float(np.linalg.norm(p1 - p0))
    w = (p1 - p0) / length
    pw = float(p0 @ w)
    dw = _lin(x, y, w[0], w[1], w[2])                              # d . w
    b = _lin(_lin(x, y, p0[0], p0[1], p0[2]), dw, 1.0, -pw, 0.0)   # d . p0 - (d . w)(p0 . w)
    t = _nearest_root(cv2.subtract(dd, cv2.multiply(dw, dw)), b, p0 @ p0 - pw * pw - cap.radius ** 2)
    s = cv2.addWeighted(cv2.multiply(t, dw), 1.0, t, 0.0, -pw)     # position of the hit along the axis [m]
    t[(s < 0) | (s > length)] = np.nan
    return t


def _frustum_side(grid: RayGrid, win: Window, fr: EllipticFrustum) -> np.ndarray:
    """Depth [m] of the frustum's side. In units of the p0 ellipse (Y = width / a0, Z = thickness / b0, s along
    the axis from p0 [m]) the side is Y^2 + Z^2 = (1 + k s)^2 with k = (taper - 1) / length: a quadric in the ray
    parameter. Of its two roots the nearer one whose s lies on the segment is the visible one (a ray nearly along
    the axis can meet the cone's other nappe first)."""
    x, y = grid.x[win], grid.y[win]
    rot = fr.frame()
    p0 = np.asarray(fr.p0, float)
    length = float(np.linalg.norm(np.subtract(fr.p1, p0)))
    k = (fr.taper - 1.0) / length
    m = np.vstack([rot[:, 0] / fr.semi_axes[0], rot[:, 1] / fr.semi_axes[1], rot[:, 2]])
    c = m @ p0
    d = [_lin(x, y, m[i, 0], m[i, 1], m[i, 2]) for i in range(3)]
    h0 = 1.0 - k * c[2]                                            # 1 + k s at the camera centre
    a = cv2.addWeighted(cv2.add(cv2.multiply(d[0], d[0]), cv2.multiply(d[1], d[1])), 1.0,
                        cv2.multiply(d[2], d[2]), -k * k, 0.0)
    b = cv2.scaleAdd(d[2], k * h0, _lin(d[0], d[1], c[0], c[1], 0.0))
    root = cv2.sqrt(cv2.addWeighted(cv2.multiply(b, b), 1.0, a, -float(c[0] ** 2 + c[1] ** 2 - h0 * h0), 0.0))
    t1, t2 = cv2.divide(cv2.subtract(b, root), a), cv2.divide(cv2.add(b, root), a)
    near, far = cv2.min(t1, t2), cv2.max(t1, t2)

    def on_segment(t):
        s = cv2.addWeighted(cv2.multiply(t, d[2]), 1.0, t, 0.0, -float(c[2]))
        return (s >= 0) & (s <= length)

    return np.where(on_segment(near), near, np.where(on_segment(far), far, np.float32(np.nan)))


def _ellipsoid(x, y, ell: Ellipsoid) -> np.ndarray:
    m = (ell.rotation / ell.semi_axes).T            # camera -> unit-sphere coordinates (S^-1 R^T)
    c = m @ np.asarray(ell.centre, float)
    d = [_lin(x, y, m[i, 0], m[i, 1], m[i, 2]) for i in range(3)]
    a = cv2.add(cv2.add(cv2.multiply(d[0], d[0]), cv2.multiply(d[1], d[1])), cv2.multiply(d[2], d[2]))
    b = cv2.scaleAdd(d[2], float(c[2]), _lin(d[0], d[1], c[0], c[1], 0.0))
    return _nearest_root(a, b, c @ c - 1.0)


def _box(x, y, box: AxisBox) -> np.ndarray:
    lo = np.asarray(box.centre, float) - box.half_size
    hi = np.asarray(box.centre, float) + box.half_size
    tx0, tx1 = np.float32(lo[0]) / x, np.float32(hi[0]) / x
    ty0, ty1 = np.float32(lo[1]) / y, np.float32(hi[1]) / y
    t_in = np.fmax(np.fmax(np.fmin(tx0, tx1), np.fmin(ty0, ty1)), np.float32(lo[2]))
    t_out = np.fmin(np.fmin(np.fmax(tx0, tx1), np.fmax(ty0, ty1)), np.float32(hi[2]))
    inside_x = (x != 0) | ((lo[0] <= 0) & (hi[0] >= 0))
    inside_y = (y != 0) | ((lo[1] <= 0) & (hi[1] >= 0))
    return np.where((t_in <= t_out) & (t_in > _NEAR) & inside_x & inside_y, t_in, np.inf)
