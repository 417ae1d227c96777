"""Palm pose and open/closed state from the 21 hand landmarks of MediaPipe Hands (pure geometry, no MediaPipe).

Landmark numbering (MediaPipe's): 0 wrist; thumb 1-4; index 5-8, middle 9-12, ring 13-16, little 17-20 (each
finger MCP, PIP, DIP, tip). ``shape`` is the hand's metric 3-D shape (MediaPipe's world landmarks): axes parallel to
the camera's optical frame (x right, y down, z forward), origin anywhere; only its shape and orientation are used.
"""
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics

WRIST, INDEX_MCP, MIDDLE_MCP, LITTLE_MCP = 0, 5, 9, 17
FINGER_MCPS = (5, 9, 13, 17)
FINGER_PIPS = (6, 10, 14, 18)       # index, middle, ring, little (the thumb is not used for open/closed)
FINGER_TIPS = (8, 12, 16, 20)
PALM_POINTS = (0, 1, 5, 9, 13, 17)  # the rigid part of the hand: wrist, thumb CMC and the four finger MCPs
LANDMARK_COUNT = 21


@dataclass(frozen=True)
class HandLandmarks:
    """One hand as a landmark model reports it."""

    pixels: np.ndarray   # (21, 2) [px] landmark columns and rows in the (undistorted) image
    shape: np.ndarray    # (21, 3) [m] metric hand shape, axes parallel to the optical frame
    right_hand: bool     # a right hand (the palm normal's sign depends on it)
    score: float         # [0..1] the model's confidence in this hand (its handedness score)


def palm_centre(points: np.ndarray) -> np.ndarray:
    """Palm centre of landmarks (21, 2 or 3): halfway between the wrist and the mean of the four finger MCPs."""
    points = np.asarray(points, float)
    return 0.5 * points[WRIST] + 0.5 * points[list(FINGER_MCPS)].mean(axis=0)


def palm_length(points: np.ndarray) -> float:
    """Wrist to middle-finger MCP distance [m or px] of landmarks (21, 2 or 3)."""
    points = np.asarray(points, float)
    return float(np.linalg.norm(points[MIDDLE_MCP] - points[WRIST]))


def palm_rotation(shape: np.ndarray, right_hand: bool) -> np.ndarray:
    """Rotation matrix (columns x, y, z) of the palm frame in the optical frame: z = palm normal out of the palm
    (from the wrist / index MCP / little-finger MCP plane; its sign follows the handedness), x = from the wrist
    towards the middle-finger MCP, in the palm plane."""
    shape = np.asarray(shape, float)
    normal = np.cross(shape[INDEX_MCP] - shape[WRIST], shape[LITTLE_MCP] - shape[WRIST])
    normal /= np.linalg.norm(normal)
    if not right_hand:
        normal = -normal
    towards_fingers = shape[MIDDLE_MCP] - shape[WRIST]
    x_axis = towards_fingers - np.dot(towards_fingers, normal) * normal
    x_axis /= np.linalg.norm(x_axis)
    return np.column_stack([x_axis, np.cross(normal, x_axis), normal])


def palm_quaternion(shape: np.ndarray, right_hand: bool) -> np.ndarray:
    """Quaternion (x, y, z, w) of :func:`palm_rotation`."""
    return Rotation.from_matrix(palm_rotation(shape, right_hand)).as_quat()


def palm_plane_rms(shape: np.ndarray) -> float:
    """RMS distance [m] of the wrist and the four finger MCPs from their least-squares plane."""
    points = np.asarray(shape, float)[[WRIST, *FINGER_MCPS]]
    singular = np.linalg.svd(points - points.mean(axis=0), compute_uv=False)
    return float(singular[2] / np.sqrt(points.shape[0]))


def finger_extension(shape: np.ndarray) -> np.ndarray:
    """Per finger (index, middle, ring, little): tip-to-wrist over PIP-to-wrist distance [1]. About 1.3-1.4 for a
    straight finger, below 1 for a curled one; independent of the hand's size and of the view (3-D shape)."""
    shape = np.asarray(shape, float)
    tips = np.linalg.norm(shape[list(FINGER_TIPS)] - shape[WRIST], axis=1)
    pips = np.linalg.norm(shape[list(FINGER_PIPS)] - shape[WRIST], axis=1)
    return tips / np.maximum(pips, 1e-9)


def openness(extension: np.ndarray, threshold: float, scale: float) -> tuple:
    """(is_open, confidence [0..1]) from the four finger extensions: each finger counts as extended with a
    logistic weight around ``threshold`` (width ``scale``); the hand is open when more than 2.5 of the four are.
    Confidence is 1 at 4 (or 0) extended fingers and falls linearly to 0 at 2.5."""
    extended = float(np.sum(1.0 / (1.0 + np.exp(-(np.asarray(extension, float) - threshold) / scale))))
    return extended > 2.5, float(min(1.0, abs(extended - 2.5) / 1.5))


def camera_translation(shape: np.ndarray, pixels: np.ndarray, intrinsics: CameraIntrinsics,
                       indices=PALM_POINTS) -> np.ndarray:
    """Translation t [m] that puts the metric ``shape`` (21, 3) where the camera sees ``pixels`` (21, 2): the
    linear least-squares solution of u = fx (X + tx) / (Z + tz) + cx, v = fy (Y + ty) / (Z + tz) + cy over the
    landmarks ``indices`` (the rigid palm by default). Landmark i is then at shape[i] + t in the optical frame."""
    k = intrinsics
    p = np.asarray(shape, float)[list(indices)]
    du = np.asarray(pixels, float)[list(indices), 0] - k.cx
    dv = np.asarray(pixels, float)[list(indices), 1] - k.cy
    n = p.shape[0]
    a = np.zeros((2 * n, 3))
    a[:n, 0], a[:n, 2] = k.fx, -du
    a[n:, 1], a[n:, 2] = k.fy, -dv
    b = np.concatenate([du * p[:, 2] - k.fx * p[:, 0], dv * p[:, 2] - k.fy * p[:, 1]])
    return np.linalg.lstsq(a, b, rcond=None)[0]
