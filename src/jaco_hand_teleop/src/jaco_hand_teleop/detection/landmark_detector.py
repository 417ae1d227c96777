"""Hand detection on a colour image from hand landmarks: palm centre, orientation and open/closed from the landmark
geometry (landmark_geometry), metric depth from an aligned depth image when there is one, else from the hand's
apparent size and a nominal palm length. The landmark model is passed in (MediaPipeHands, or a stand-in in tests)."""
from dataclasses import dataclass
from typing import Callable, List, Optional, Sequence

import cv2
import numpy as np

from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics
from jaco_hand_teleop.detection import landmark_geometry as geometry
from jaco_hand_teleop.detection.landmark_detector_config import LandmarkDetectorConfig
from jaco_hand_teleop.detection.landmark_geometry import HandLandmarks
from jaco_hand_teleop.hand_observation import HandObservation

DEPTH_FROM_IMAGE = "depth image"
DEPTH_FROM_SIZE = "palm size"


@dataclass(frozen=True)
class LandmarkDetection:
    """The observation and how it was made."""

    observation: HandObservation
    status: str                      # "hand", "no hand" or "invalid image"
    depth_source: str = ""           # DEPTH_FROM_IMAGE or DEPTH_FROM_SIZE when a hand was found
    landmarks: Optional[HandLandmarks] = None  # the reported hand's landmarks (pixels as in the image)
    message: str = ""


class LandmarkDetector:
    """Turns the landmarks of the largest hand in an image into a :class:`HandObservation`."""

    def __init__(self, cfg: LandmarkDetectorConfig, landmarker: Callable[[np.ndarray], List[HandLandmarks]]):
        self.cfg = cfg
        self.landmarker = landmarker

    def detect(self, rgb: np.ndarray, intrinsics: CameraIntrinsics, stamp: float,
               depth: Optional[np.ndarray] = None, distortion: Sequence[float] = ()) -> LandmarkDetection:
        """Detect in ``rgb`` (HxWx3 uint8, RGB order) seen by ``intrinsics`` at ``stamp`` [s]. ``depth``: an
        image registered to the colour image (any resolution of the same view; uint16 [mm] or float [m], 0 or
        NaN = no reading). ``distortion``: plumb_bob coefficients of the colour image (empty: undistorted)."""
        absent = HandObservation.absent(stamp)
        if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
            return LandmarkDetection(absent, "invalid image", message=f"expected an HxWx3 uint8 colour image, "
                                                                       f"got {rgb.shape} {rgb.dtype}")
        if (rgb.shape[1], rgb.shape[0]) != (intrinsics.width, intrinsics.height):
            return LandmarkDetection(absent, "invalid image",
                                     message=f"image is {rgb.shape[1]}x{rgb.shape[0]}, camera_info says "
                                             f"{intrinsics.width}x{intrinsics.height}")
        hands = self.landmarker(rgb)
        if not hands:
            return LandmarkDetection(absent, "no hand")
        hand = max(hands, key=lambda h: geometry.palm_length(h.pixels))
        observation, source = self._observe(hand, intrinsics, stamp, depth, distortion)
        if not observation.is_finite():
            return LandmarkDetection(absent, "no hand", message="degenerate landmarks")
        return LandmarkDetection(observation, "hand", source, hand)

    def _observe(self, hand: HandLandmarks, k: CameraIntrinsics, stamp: float, depth, distortion):
        cfg = self.cfg
        pixels = _undistorted(hand.pixels, k, distortion)
        shape = hand.shape * (cfg.palm_length / geometry.palm_length(hand.shape))
        is_open, open_confidence = geometry.openness(geometry.finger_extension(shape), cfg.extension_threshold,
                                                     cfg.extension_scale)
        centre_px = geometry.palm_centre(pixels)
        position = geometry.palm_centre(shape) + geometry.camera_translation(shape, pixels, k)
        source = DEPTH_FROM_SIZE
        if depth is not None:
            surface = self._depth_at(depth, centre_px, geometry.palm_length(pixels), k)
            if surface is not None:
                seen = k.back_project(centre_px[0], centre_px[1], surface)
                offset = cfg.depth_offset_open if is_open else cfg.depth_offset_closed
                position = seen + offset * seen / np.linalg.norm(seen)
                source = DEPTH_FROM_IMAGE
        plane = 1.0 / (1.0 + (geometry.palm_plane_rms(shape) / cfg.plane_rms_scale) ** 2)
        u, v = np.rint(geometry.palm_centre(hand.pixels)).astype(int)
        observation = HandObservation(
            stamp=stamp, present=True, position=position,
            orientation=geometry.palm_quaternion(shape, hand.right_hand),
            orientation_confidence=float(np.clip(2.0 * hand.score - 1.0, 0.0, 1.0) * plane),
            is_open=is_open, open_confidence=open_confidence, confidence=float(np.clip(hand.score, 0.0, 1.0)),
            u=int(np.clip(u, 0, k.width - 1)), v=int(np.clip(v, 0, k.height - 1)))
        return observation, source

    def _depth_at(self, depth: np.ndarray, centre_px: np.ndarray, palm_px: float, k: CameraIntrinsics):
        """Median depth [m] in the disc of ``depth_disc`` palm lengths at the palm centre (colour image pixels,
        scaled to the depth image), or None without readings there."""
        depth = np.asarray(depth)
        scale_x, scale_y = depth.shape[1] / k.width, depth.shape[0] / k.height
        cu, cv = centre_px[0] * scale_x, centre_px[1] * scale_y
        radius = max(1.0, self.cfg.depth_disc * palm_px * scale_x)
        c0, c1 = int(max(0, np.floor(cu - radius))), int(min(depth.shape[1], np.ceil(cu + radius) + 1))
        r0, r1 = int(max(0, np.floor(cv - radius))), int(min(depth.shape[0], np.ceil(cv + radius) + 1))
        if c0 >= c1 or r0 >= r1:
            return None
        rows, cols = np.mgrid[r0:r1, c0:c1]
        window = depth[r0:r1, c0:c1].astype(float)
        if depth.dtype == np.uint16:
            window = window / 1000.0
        inside = ((cols - cu) ** 2 + (rows - cv) ** 2 <= radius ** 2) & np.isfinite(window) & \
                 (window >= self.cfg.min_range) & (window <= self.cfg.max_range)
        return float(np.median(window[inside])) if np.any(inside) else None


def _undistorted(pixels: np.ndarray, k: CameraIntrinsics, distortion: Sequence[float]) -> np.ndarray:
    """Pixels (N, 2) [px] of a plumb_bob-distorted image moved to where an ideal pinhole camera sees them."""
    if not any(distortion):
        return pixels
    points = cv2.undistortPoints(pixels.reshape(-1, 1, 2), k.k_matrix, np.asarray(distortion, float), P=k.k_matrix)
    return points.reshape(-1, 2)
