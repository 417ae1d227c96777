"""A parametric right hand: an ellipsoid palm with a knuckle ridge and capsule phalanges, opened or closed.

Palm frame (HandPose.orientation): origin = palm centre (mid-way between palm and back of the hand), z = palm
normal out of the palm, x = palm centre -> middle finger, y = z x x (towards the thumb of a right hand).
Flexion curls the fingers towards +z, so a fist is a compact ball in front of the palm: the four fingers touch
side by side, their middle phalanges form its front and the thumb lies across them.
"""
from typing import List

import numpy as np
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.camera.primitives import Capsule, Ellipsoid, Part

PALM_HALF_THICKNESS = 0.016   # [m] palm centre to palm surface along the palm normal
PALM_SEMI_AXES = (0.055, 0.043, PALM_HALF_THICKNESS)   # [m] along palm x, y, z
PALM_CENTRE_OFFSET = (-0.005, 0.0, 0.0)                # [m] ellipsoid centre in the palm frame
KNUCKLES = ((0.036, -0.027, 0.0), (0.036, 0.027, 0.0), 0.013)   # [m] ridge capsule ends and radius
FIST_PALM_WIDTH = 0.90     # palm and knuckle ridge width in a fist / open (the metacarpals arch)
WRIST_IN_PALM = (-0.052, 0.0, 0.0)                     # [m] where the forearm starts

# (knuckle position [m], phalanx lengths proximal/middle/distal [m], radius [m], spread when open [deg], knuckle
# shift in a fist [m]: the fingers close up side by side and the ring and little metacarpals flex towards the
# palm, so that the four middle phalanges form one front)
FINGERS = (
    ((0.040, 0.026, 0.0), (0.042, 0.025, 0.021), 0.0095, 9.0, (0.0, -0.0004, 0.003)),     # index
    ((0.044, 0.008, 0.0), (0.046, 0.029, 0.023), 0.0098, 1.0, (0.0, -0.0005, 0.0)),        # middle
    ((0.041, -0.010, 0.0), (0.043, 0.027, 0.022), 0.0093, -7.0, (0.0, -0.0004, 0.002)),    # ring
    ((0.034, -0.027, 0.0), (0.034, 0.020, 0.019), 0.0083, -16.0, (0.0, 0.0002, 0.008)),    # little
)
FLEX_OPEN_DEG = (4.0, 5.0, 3.0)        # joint flexions of a relaxed open hand [deg]
FLEX_CLOSED_DEG = (85.0, 105.0, 65.0)  # joint flexions of a fist [deg]

THUMB_BASE = (-0.030, 0.030, 0.004)                  # [m]
THUMB_LENGTHS = (0.042, 0.032, 0.027)                # metacarpal, proximal, distal [m]
THUMB_RADIUS = 0.0105                                # [m]
THUMB_DIRS_OPEN = ((0.55, 0.80, 0.15), (0.75, 0.64, 0.10), (0.85, 0.50, 0.10))
THUMB_DIRS_CLOSED = ((0.90, 0.23, 0.36), (0.59, -0.47, 0.65), (0.23, -0.92, 0.31))   # across the fingers


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def hand_primitives(position, orientation, openness: float) -> List:
    """Primitives of a hand with its palm centre at ``position`` [m] and palm frame ``orientation`` (quaternion
    x, y, z, w), both in the camera frame; ``openness`` 0 = fist .. 1 = open. The hand closes along a smooth curve
    of ``openness`` that is flat at both ends (0..0.15 is practically a fist, 0.85..1 an open hand)."""
    o = float(np.clip(openness, 0.0, 1.0))
    c = 1.0 - o ** 3 * (10.0 + o * (6.0 * o - 15.0))   # closure 1 = fist .. 0 = open, flat at both ends
    rot = Rotation.from_quat(orientation).as_matrix()
    origin = np.asarray(position, float)

    def to_cam(p):
        return origin + rot @ np.asarray(p, float)

    arch = np.array([1.0, 1.0 - c * (1.0 - FIST_PALM_WIDTH), 1.0])   # scales palm y
    prims = [Ellipsoid(to_cam(PALM_CENTRE_OFFSET), rot, arch * PALM_SEMI_AXES, Part.PALM),
             Capsule(to_cam(arch * KNUCKLES[0]), to_cam(arch * KNUCKLES[1]), KNUCKLES[2], Part.PALM)]
    flex = np.radians(np.array(FLEX_OPEN_DEG) + c * (np.array(FLEX_CLOSED_DEG) - FLEX_OPEN_DEG))
    for knuckle, lengths, radius, spread_deg, fist_shift in FINGERS:
        phi = np.radians(spread_deg) * (1.0 - c)
        in_plane = np.array([np.cos(phi), np.sin(phi), 0.0])
        joint, theta = np.asarray(knuckle, float) + c * np.asarray(fist_shift), 0.0
        for length, bend in zip(lengths, flex):
            theta += bend
            nxt = joint + length * (np.cos(theta) * in_plane + np.array([0.0, 0.0, np.sin(theta)]))
            prims.append(Capsule(to_cam(joint), to_cam(nxt), radius, Part.FINGER, start_cap=theta == flex[0]))
            joint = nxt
    joint = np.asarray(THUMB_BASE, float)
    for i, (length, d_open, d_closed) in enumerate(zip(THUMB_LENGTHS, THUMB_DIRS_OPEN, THUMB_DIRS_CLOSED)):
        direction = _unit((1.0 - c) * _unit(np.array(d_open)) + c * _unit(np.array(d_closed)))
        nxt = joint + length * direction
        prims.append(Capsule(to_cam(joint), to_cam(nxt), THUMB_RADIUS, Part.THUMB, start_cap=i == 0))
        joint = nxt
    return prims


def wrist_point(position, orientation) -> np.ndarray:
    """Camera-frame point [m] where the forearm leaves the palm."""
    return np.asarray(position, float) + Rotation.from_quat(orientation).as_matrix() @ np.array(WRIST_IN_PALM)
