"""Solid primitives the synthetic camera renders, each tagged with the body part it belongs to (camera frame)."""
import enum
from dataclasses import dataclass
from typing import Tuple

import numpy as np

Vec3 = Tuple[float, float, float]


class Part(enum.IntEnum):
    """What a pixel shows (RenderedFrame.labels)."""

    NOTHING = 0
    PALM = 1
    FINGER = 2
    THUMB = 3
    FOREARM = 4
    UPPER_ARM = 5
    TORSO = 6
    HEAD = 7
    FURNITURE = 8
    WALL = 9
    FLOOR = 10


HAND_PARTS = (Part.PALM, Part.FINGER, Part.THUMB)


@dataclass(frozen=True)
class Capsule:
    """Segment p0 -> p1 [m] swept by a sphere of ``radius`` [m]. ``start_cap`` False leaves out the sphere at
    p0 when the previous capsule of a chain already ends in the same sphere (same solid, less work)."""

    p0: np.ndarray
    p1: np.ndarray
    radius: float
    part: Part
    start_cap: bool = True


@dataclass(frozen=True)
class Ellipsoid:
    """Ellipsoid at ``centre`` [m] whose axes are the columns of ``rotation`` with half-lengths ``semi_axes`` [m]."""

    centre: np.ndarray
    rotation: np.ndarray
    semi_axes: np.ndarray
    part: Part


@dataclass(frozen=True)
class EllipticFrustum:
    """A limb flattened across its axis: the segment p0 -> p1 [m] swept by an ellipse whose half-width lies along
    the unit vector ``width_axis`` (perpendicular to the segment) and half-thickness along (p1 - p0) x
    width_axis. ``semi_axes`` (half-width, half-thickness) [m] at p0 grow linearly by the factor ``taper`` at p1
    (an elliptic cone). Each end is closed by a half-ellipsoid as deep along the axis as the end is thick."""

    p0: np.ndarray
    p1: np.ndarray
    width_axis: np.ndarray
    semi_axes: Tuple[float, float]
    taper: float
    part: Part

    def frame(self) -> np.ndarray:
        """Columns: width axis, thickness axis, axis p0 -> p1 (unit vectors, camera frame)."""
        axis = np.subtract(self.p1, self.p0)
        axis = axis / np.linalg.norm(axis)
        return np.column_stack([self.width_axis, np.cross(axis, self.width_axis), axis])

    def ends(self):
        """((centre [m], (half-width, half-thickness) [m])) of the p0 and p1 end ellipses."""
        return ((np.asarray(self.p0, float), tuple(self.semi_axes)),
                (np.asarray(self.p1, float), tuple(np.multiply(self.semi_axes, self.taper))))

    def end_caps(self):
        """The two half-ellipsoid caps as whole Ellipsoids (their inner halves lie inside the frustum)."""
        rot = self.frame()
        return tuple(Ellipsoid(end, rot, np.array([a, b, b]), self.part) for end, (a, b) in self.ends())


@dataclass(frozen=True)
class AxisBox:
    """Box aligned with the camera axes: ``centre`` and ``half_size`` [m] (x right, y down, z forward)."""

    centre: Vec3
    half_size: Vec3
    part: Part = Part.FURNITURE


def bounding_box(prim) -> Tuple[np.ndarray, np.ndarray]:
    """Axis-aligned (low, high) corners [m] enclosing the primitive (an EllipticFrustum: its side, without the
    end caps)."""
    if isinstance(prim, Capsule):
        return np.minimum(prim.p0, prim.p1) - prim.radius, np.maximum(prim.p0, prim.p1) + prim.radius
    if isinstance(prim, Ellipsoid):
        half = np.abs(prim.rotation) @ prim.semi_axes
        return prim.centre - half, prim.centre + half
    if isinstance(prim, EllipticFrustum):   # the side only: each end ellipse's exact extent
        rot = prim.frame()
        ends = [(end, np.hypot(a * rot[:, 0], b * rot[:, 1])) for end, (a, b) in prim.ends()]
        return np.minimum(*(c - h for c, h in ends)), np.maximum(*(c + h for c, h in ends))
    centre, half = np.asarray(prim.centre, float), np.asarray(prim.half_size, float)
    return centre - half, centre + half
