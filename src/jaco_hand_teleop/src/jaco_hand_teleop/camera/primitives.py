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
class AxisBox:
    """Box aligned with the camera axes: ``centre`` and ``half_size`` [m] (x right, y down, z forward)."""

    centre: Vec3
    half_size: Vec3
    part: Part = Part.FURNITURE


def bounding_box(prim) -> Tuple[np.ndarray, np.ndarray]:
    """Axis-aligned (low, high) corners [m] enclosing the primitive."""
    if isinstance(prim, Capsule):
        return np.minimum(prim.p0, prim.p1) - prim.radius, np.maximum(prim.p0, prim.p1) + prim.radius
    if isinstance(prim, Ellipsoid):
        half = np.abs(prim.rotation) @ prim.semi_axes
        return prim.centre - half, prim.centre + half
    centre, half = np.asarray(prim.centre, float), np.asarray(prim.half_size, float)
    return centre - half, centre + half
