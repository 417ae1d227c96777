"""The plain reference method for the benchmark: nearest depth blob + distance transform + convexity defects,
no tracking, no body handling, no orientation."""
import cv2
import numpy as np

from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics
from jaco_hand_teleop.detection.depth_image import InvalidDepthImage, prepare_depth
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.hand_observation import HandObservation

BLOB_DEPTH = 0.15      # [m] the blob is everything within this of the nearest reading
DEFECT_DEPTH = 0.3     # [palm radii] convexity defects deeper than this are gaps between fingers
OPEN_DEFECTS = 3       # this many such gaps make an open hand


class BaselineDetector:
    """Nearest blob: pixels within BLOB_DEPTH of the nearest reading, largest 8-connected part; a hand when its
    area is within the config's hand area limits; palm centre = distance-transform maximum; open when the
    outline has OPEN_DEFECTS deep convexity defects."""

    def __init__(self, intrinsics: CameraIntrinsics, cfg: DetectorConfig):
        self.intrinsics, self.cfg = intrinsics, cfg

    def detect(self, depth: np.ndarray, stamp: float) -> HandObservation:
        """The observation for ``depth`` (uint16 [mm] or float [m]) at ``stamp`` [s]."""
        cam, cfg = self.intrinsics, self.cfg
        try:
            image = prepare_depth(depth, cam.width, cam.height, 1, cfg.min_range, cfg.max_range)
        except InvalidDepthImage:
            return HandObservation.absent(stamp)
        metres = image.coarse
        valid = metres > 0
        if not valid.any():
            return HandObservation.absent(stamp)
        blob = (valid & (metres <= metres[valid].min() + BLOB_DEPTH)).view(np.uint8)
        count, labels, stats, _ = cv2.connectedComponentsWithStats(blob, connectivity=8)
        if count < 2:
            return HandObservation.absent(stamp)
        label = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
        mask = (labels == label).view(np.uint8)
        z = metres[mask > 0]
        area = float(np.dot(z, z)) / (cam.fx * cam.fy)
        if not cfg.min_hand_area <= area <= cfg.max_hand_area:
            return HandObservation.absent(stamp)
        dist = cv2.distanceTransform(mask, cv2.DIST_L2, 5)
        v, u = np.unravel_index(int(np.argmax(dist)), dist.shape)
        radius = float(dist[v, u])
        window = metres[max(0, v - 2):v + 3, max(0, u - 2):u + 3]
        depth_at = float(np.median(window[window > 0])) + cfg.palm_offset_open
        contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        contour = max(contours, key=cv2.contourArea)
        gaps = 0
        hull = cv2.convexHull(contour, returnPoints=False)
        if len(hull) > 3:
            try:
                defects = cv2.convexityDefects(contour, hull)
            except cv2.error:  # self-intersecting hull indices on ragged outlines
                defects = None
            if defects is not None:
                gaps = int(np.count_nonzero(defects[:, 0, 3] / 256.0 > DEFECT_DEPTH * radius))
        return HandObservation(stamp=stamp, present=True, position=cam.back_project(u, v, depth_at),
                               is_open=gaps >= OPEN_DEFECTS, open_confidence=0.5, confidence=0.5,
                               u=int(u), v=int(v))
