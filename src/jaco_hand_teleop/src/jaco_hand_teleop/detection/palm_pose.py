"""Palm centre in 3-D and palm orientation: normal from a plane fit to the palm disc, in-plane x axis away from
the forearm (or towards the fingers when no forearm is seen)."""
from dataclasses import dataclass, replace

import numpy as np

from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.hand_parts import HandParts

PLANE_DISC = 0.8          # [palm radii] disc of points used for the plane fit
FRONT_DISC = 1.5          # [palm radii] hand (not forearm) points within this give the hand's front depth
FRONT_PERCENTILE = 3.0    # robust "nearest point" of the hand (single noisy pixels do not count)
MAX_FIT_POINTS = 300      # the plane fit sub-samples to about this many points
MIN_DIRECTION_PIXELS = 20  # [image px] smaller forearm / finger areas give no direction cue
FIST_TRUST = 0.5         # orientation confidence factor of a fist (roll about the x axis not observed)
DIRECTION_TRUST = {"forearm": 1.0, "fingers": 0.6, "none": 0.0}  # how far each x-axis cue is trusted


@dataclass(frozen=True)
class PalmPose:
    """Palm centre and orientation in the camera optical frame."""

    surface_point: np.ndarray  # [m] palm (or fist) surface point seen at the palm centre pixel
    disc_centroid: np.ndarray  # [m] mean of the visible points of the palm disc (the surface point if none)
    front_gap: float          # [m] disc centroid behind the hand's nearest part (within FRONT_DISC), along its ray
    orientation: np.ndarray   # quaternion (x, y, z, w): z = palm normal towards the camera, x = to the fingers
    normal: np.ndarray        # unit palm normal (the orientation's z axis)
    finger_axis: np.ndarray   # unit vector towards the middle finger (the orientation's x axis)
    confidence: float         # [0..1] of the orientation
    plane_rms: float          # [m] residual of the plane fit
    direction_cue: str        # "forearm", "fingers" or "none": what fixed the x axis
    hand_direction: np.ndarray  # unit 3-D vector forearm -> palm (or palm -> fingers), not projected on the plane
    pixel: tuple              # (u, v) [px] palm centre column and row in the image


def hand_points(parts: HandParts, select: np.ndarray, intrinsics: CameraIntrinsics, limit: int) -> np.ndarray:
    """Camera-frame points [m] (N x 3) of the selected pixels of ``parts`` that have a reading, sub-sampled to ~limit."""
    return _pixel_points(parts, *np.nonzero(select & (parts.depth > 0)), intrinsics, limit)


def _pixel_points(parts: HandParts, rows: np.ndarray, cols: np.ndarray, intrinsics: CameraIntrinsics,
                  limit: int) -> np.ndarray:
    """Camera-frame points [m] (N x 3) of crop pixels (``rows``, ``cols``) with a reading, sub-sampled to ~limit."""
    stride = max(1, rows.size // limit)
    rows, cols = rows[::stride], cols[::stride]
    return intrinsics.back_project(*parts.image_pixels(rows, cols), parts.depth[rows, cols])


def estimate_palm_pose(parts: HandParts, intrinsics: CameraIntrinsics, cfg: DetectorConfig) -> PalmPose:
    """The palm's surface point and orientation seen by the camera ``intrinsics``."""
    u, v = parts.image_pixels(parts.centre[0], parts.centre[1])
    surface_point = intrinsics.back_project(u, v, parts.surface_depth)
    rows, cols = np.nonzero((parts.radial <= FRONT_DISC) & parts.mask & ~parts.forearm & (parts.depth > 0))
    in_disc = parts.radial[rows, cols] <= PLANE_DISC
    disc = _pixel_points(parts, rows[in_disc], cols[in_disc], intrinsics, MAX_FIT_POINTS)
    normal = np.array([0.0, 0.0, -1.0])
    rms = np.inf
    centroid = disc.mean(axis=0) if disc.shape[0] else surface_point
    if disc.shape[0] >= 3:
        centred = disc - centroid
        _, singular, vt = np.linalg.svd(centred, full_matrices=False)
        normal = vt[2] if vt[2][2] < 0 else -vt[2]
        rms = float(singular[2] / np.sqrt(disc.shape[0]))
    ray = centroid / np.linalg.norm(centroid)
    front = _pixel_points(parts, rows, cols, intrinsics, MAX_FIT_POINTS) @ ray
    k = int(FRONT_PERCENTILE / 100.0 * (front.size - 1))
    front_gap = float(centroid @ ray - np.partition(front, k)[k]) if front.size else 0.0
    cue, direction = "none", np.array([0.0, -1.0, 0.0])
    for name, select, sign in (("forearm", parts.forearm, -1.0), ("fingers", parts.fingers, 1.0)):
        if np.count_nonzero(select) * parts.step ** 2 >= MIN_DIRECTION_PIXELS:
            cue = name
            direction = sign * (hand_points(parts, select, intrinsics, MAX_FIT_POINTS).mean(axis=0) - centroid)
            break
    x_axis = direction - np.dot(direction, normal) * normal
    if np.linalg.norm(x_axis) < 1e-9 or np.linalg.norm(direction) < 1e-9:
        cue, x_axis = "none", np.cross([1.0, 0.0, 0.0], normal)
        direction = x_axis
    x_axis /= np.linalg.norm(x_axis)
    plane_confidence = 1.0 / (1.0 + (rms / cfg.plane_rms_scale) ** 2)
    return PalmPose(surface_point=surface_point, disc_centroid=centroid, front_gap=front_gap, finger_axis=x_axis,
                    orientation=_quaternion(x_axis, normal), normal=normal,
                    confidence=float(plane_confidence * DIRECTION_TRUST[cue]), plane_rms=rms, direction_cue=cue,
                    hand_direction=direction / np.linalg.norm(direction), pixel=(int(round(u)), int(round(v))))


def fist_pose(pose: PalmPose) -> PalmPose:
    """``pose`` for a closed fist: its visible front (curled fingers over the palm) is no palm plane, so the
    normal is taken as the direction towards the camera perpendicular to the forearm -> palm direction, which
    becomes the x axis; the roll about that axis is not observed, and the confidence says so."""
    ray = pose.disc_centroid / np.linalg.norm(pose.disc_centroid)
    x_axis = pose.hand_direction
    normal = np.dot(ray, x_axis) * x_axis - ray
    if pose.direction_cue == "none" or np.linalg.norm(normal) < 1e-6:
        return replace(pose, confidence=pose.confidence * FIST_TRUST)
    normal /= np.linalg.norm(normal)
    return replace(pose, normal=normal, finger_axis=x_axis, orientation=_quaternion(x_axis, normal),
                   confidence=DIRECTION_TRUST[pose.direction_cue] * FIST_TRUST)


def _quaternion(x_axis: np.ndarray, z_axis: np.ndarray) -> np.ndarray:
    """Quaternion (x, y, z, w) of the right-handed frame with these orthonormal x and z axes (Shepperd's method:
    the largest of w, x, y, z is found first, so no division by a small number; plain floats: 3-vectors)."""
    (m00, m10, m20), (m02, m12, m22) = x_axis.tolist(), z_axis.tolist()
    m01, m11, m21 = m12 * m20 - m22 * m10, m22 * m00 - m02 * m20, m02 * m10 - m12 * m00  # y = z x x
    trace = m00 + m11 + m22
    if trace >= max(m00, m11, m22):
        q = (m21 - m12, m02 - m20, m10 - m01, 1.0 + trace)
    elif m00 >= max(m11, m22):
        q = (1.0 + m00 - m11 - m22, m01 + m10, m02 + m20, m21 - m12)
    elif m11 >= m22:
        q = (m01 + m10, 1.0 + m11 - m00 - m22, m12 + m21, m02 - m20)
    else:
        q = (m02 + m20, m12 + m21, 1.0 + m22 - m00 - m11, m10 - m01)
    q = np.array(q)
    return q / np.linalg.norm(q)
