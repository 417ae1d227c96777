"""A parametric right hand: an ellipsoid palm with a knuckle ridge and capsule phalanges, opened or closed.

Palm frame (HandPose.orientation): origin = palm centre (mid-way between palm and back of the hand), z = palm
normal out of the palm, x = palm centre -> middle finger, y = z x x (towards the thumb of a right hand).
Flexion curls the fingers towards +z, so a fist is a compact ball in front of the palm.
"""
from typing import List

import numpy as np
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.camera.primitives import Capsule, Ellipsoid, Part

PALM_HALF_THICKNESS = 0.016   # [m] palm centre to palm surface along the palm normal
PALM_SEMI_AXES = (0.055, 0.043, PALM_HALF_THICKNESS)   # [m] along palm x, y, z
PALM_CENTRE_OFFSET = (-0.005, 0.0, 0.0)                # [m] ellipsoid centre in the palm frame
KNUCKLES = ((0.036, -0.027, 0.0), (0.036, 0.027, 0.0), 0.013)   # [m] ridge capsule ends and radius
WRIST_IN_PALM = (-0.052, 0.0, 0.0)                     # [m] where the forearm starts

# (knuckle position [m], phalanx lengths proximal/middle/distal [m], radius [m], spread when open [deg])
FINGERS = (
    ((0.040, 0.026, 0.0), (0.042, 0.025, 0.021), 0.0085, 9.0),    # index
    ((0.044, 0.008, 0.0), (0.046, 0.029, 0.023), 0.0090, 1.0),    # middle
    ((0.041, -0.010, 0.0), (0.043, 0.027, 0.022), 0.0085, -7.0),  # ring
    ((0.034, -0.027, 0.0), (0.034, 0.020, 0.019), 0.0075, -16.0),  # little
)
FLEX_OPEN_DEG = (4.0, 5.0, 3.0)        # joint flexions of a relaxed open hand [deg]
FLEX_CLOSED_DEG = (85.0, 105.0, 65.0)  # joint flexions of a fist [deg]

THUMB_BASE = (-0.030, 0.030, 0.004)                  # [m]
THUMB_LENGTHS = (0.042, 0.032, 0.027)                # metacarpal, proximal, distal [m]
THUMB_RADIUS = 0.0105                                # [m]
THUMB_DIRS_OPEN = ((0.55, 0.80, 0.15), (0.75, 0.64, 0.10), (0.85, 0.50, 0.10))
THUMB_DIRS_CLOSED = ((0.70, 0.35, 0.62), (0.45, -0.55, 0.70), (0.30, -0.90, 0.30))


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def hand_primitives(position, orientation, openness: float) -> List:
    """Primitives of a hand with its palm centre at ``position`` [m] and palm frame ``orientation`` (quaternion
    x, y, z, w), both in the camera frame; ``openness`` 0 = fist .. 1 = open."""
    o = float(np.clip(openness, 0.0, 1.0))
    rot = Rotation.from_quat(orientation).as_matrix()
    origin = np.asarray(position, float)

    def to_cam(p):
        return origin + rot @ np.asarray(p, float)

    prims = [Ellipsoid(to_cam(PALM_CENTRE_OFFSET), rot, np.array(PALM_SEMI_AXES), Part.PALM),
             Capsule(to_cam(KNUCKLES[0]), to_cam(KNUCKLES[1]), KNUCKLES[2], Part.PALM)]
    flex = np.radians(np.array(FLEX_OPEN_DEG) + (1.0 - o) * (np.array(FLEX_CLOSED_DEG) - FLEX_OPEN_DEG))
    for knuckle, lengths, radius, spread_deg in FINGERS:
        phi = np.radians(spread_deg) * o
        in_plane = np.array([np.cos(phi), np.sin(phi), 0.0])
        joint, theta = np.asarray(knuckle, float), 0.0
        for length, bend in zip(lengths, flex):
            theta += bend
            nxt = joint + length * (np.cos(theta) * in_plane + np.array([0.0, 0.0, np.sin(theta)]))
            prims.append(Capsule(to_cam(joint), to_cam(nxt), radius, Part.FINGER, start_cap=theta == flex[0]))
            joint = nxt
    joint = np.asarray(THUMB_BASE, float)
    for i, (length, d_open, d_closed) in enumerate(zip(THUMB_LENGTHS, THUMB_DIRS_OPEN, THUMB_DIRS_CLOSED)):
        direction = _unit(o * _unit(np.array(d_open)) + (1.0 - o) * _unit(np.array(d_closed)))
        nxt = joint + length * direction
        prims.append(Capsule(to_cam(joint), to_cam(nxt), THUMB_RADIUS, Part.THUMB, start_cap=i == 0))
        joint = nxt
    return prims


def wrist_point(position, orientation) -> np.ndarray:
    """Camera-frame point [m] where the forearm leaves the palm."""
    return np.asarray(position, float) + Rotation.from_quat(orientation).as_matrix() @ np.array(WRIST_IN_PALM)
