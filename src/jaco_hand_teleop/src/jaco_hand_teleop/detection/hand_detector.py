"""The hand detector: one depth image in, one :class:`HandObservation` out, searching around the tracked hand
first and over the whole image when that fails."""
import itertools
from dataclasses import dataclass
from typing import Iterable, Iterator, Optional, Tuple

import numpy as np

from jaco_hand_teleop.camera.intrinsics import CameraIntrinsics
from jaco_hand_teleop.detection.candidate_segmentation import HandCandidate, find_candidates
from jaco_hand_teleop.detection.depth_image import DepthImage, InvalidDepthImage, prepare_depth
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.detector_models import DetectorModels, load_detector_models
from jaco_hand_teleop.detection.hand_parts import HandParts, extract_hand_parts
from jaco_hand_teleop.detection.hand_tracker import HandTracker, TrackPrediction
from jaco_hand_teleop.detection.openness_classifier import OpennessEstimate, classify_openness
from jaco_hand_teleop.detection.palm_pose import PalmPose, estimate_palm_pose, fist_pose
from jaco_hand_teleop.hand_observation import HandObservation

MIN_VALID_FRACTION = 0.01  # a frame with fewer readings than this is reported as "no depth"
MAX_REFINED = 3            # candidates refined at full resolution per search, nearest first
STATUSES = ("hand", "no hand", "no depth", "invalid image")


@dataclass(frozen=True)
class Detection:
    """Everything one frame gave: the observation plus why, and the parts for a debug image."""

    observation: HandObservation
    status: str                        # one of STATUSES
    message: str = ""                  # why the frame was unusable ("invalid image", "no depth")
    tracked: bool = False              # found in the tracking window (no full search)
    candidates: int = 0                # palm placements refined (candidates, or hypotheses of them)
    parts: Optional[HandParts] = None
    pose: Optional[PalmPose] = None
    openness: Optional[OpennessEstimate] = None


def _hand_confidence(palm_radius: float, cfg: DetectorConfig) -> float:
    """[0..1]: 1 in the middle half of the allowed palm radius range, falling to 0.3 at its ends."""
    low, high = cfg.min_palm_radius, cfg.max_palm_radius
    quarter = (high - low) / 4.0
    inside = min(palm_radius - low, high - palm_radius)
    return float(np.clip(0.3 + 0.7 * inside / quarter, 0.0, 1.0))


def palm_centre(pose: PalmPose, is_open: bool, cfg: DetectorConfig) -> np.ndarray:
    """Palm centre [m]: the mean visible point of the palm disc moved away from the camera along its viewing ray
    by the calibrated offset of an open hand or a fist (independent of the estimated orientation). A fist's
    offset shrinks by ``cfg.fist_front_weight`` times the disc's depth behind the fist's nearest part: the palm
    centre keeps its distance behind the curled fingers' front, however the fist is turned."""
    offset = cfg.palm_offset_open if is_open else cfg.palm_offset_closed - cfg.fist_front_weight * pose.front_gap
    ray = pose.disc_centroid / np.linalg.norm(pose.disc_centroid)
    return pose.disc_centroid + offset * ray


def detector_depth_image(depth: np.ndarray, intrinsics: CameraIntrinsics, cfg: DetectorConfig) -> DepthImage:
    """The validated :class:`DepthImage` the detector searches (coarse step and hole filling for the camera's
    focal length). Raises InvalidDepthImage."""
    focal = float(np.sqrt(intrinsics.fx * intrinsics.fy))
    return prepare_depth(depth, intrinsics.width, intrinsics.height, cfg.coarse_step(focal), cfg.min_range,
                         cfg.max_range, cfg.hole_fill_px(focal), cfg.dense_fraction)


class HandDetector:
    """Detects the palm in depth images of the camera ``intrinsics``, with the learned ``models`` (default: those
    ``cfg`` names; loading them raises ModelFileError naming the parameter)."""

    def __init__(self, intrinsics: CameraIntrinsics, cfg: DetectorConfig, models: Optional[DetectorModels] = None):
        self.intrinsics, self.cfg = intrinsics, cfg
        self.models = load_detector_models(cfg) if models is None else models
        self.focal = float(np.sqrt(intrinsics.fx * intrinsics.fy))  # [px] focal length (mean of fx and fy)
        self.tracker = HandTracker(cfg)

    def detect(self, depth: np.ndarray, stamp: float) -> Detection:
        """Detect the hand in ``depth`` (uint16 [mm] or float [m], 0/NaN = no reading) taken at ``stamp`` [s].

        Never raises on bad input: an unusable image gives an absent observation with status and message."""
        cfg, cam = self.cfg, self.intrinsics
        try:
            image = detector_depth_image(depth, cam, cfg)
        except InvalidDepthImage as exc:
            return Detection(HandObservation.absent(stamp), "invalid image", message=str(exc))
        if image.valid_fraction < MIN_VALID_FRACTION:
            return Detection(HandObservation.absent(stamp), "no depth",
                             message=f"only {100 * image.valid_fraction:.1f} % of the pixels have a reading")
        prediction = self.tracker.predict(stamp)
        found, considered, tracked = None, 0, False
        if prediction is not None:
            candidates = find_candidates(image, cam.fx, cam.fy, cfg,
                                         *self._window(prediction, image.step, image.coarse.shape))
            found, considered = self._first_hand(image, self._near_prediction(candidates, prediction, image.step))
            tracked = found is not None
        if found is None:
            found, examined = self._first_hand(image, find_candidates(image, cam.fx, cam.fy, cfg))
            considered += examined
        if found is None:
            return Detection(HandObservation.absent(stamp), "no hand", candidates=considered)
        parts, openness, pose, palm_radius = found
        position = palm_centre(pose, openness.is_open, cfg)
        self.tracker.update(stamp, position)
        observation = HandObservation(
            stamp=stamp, present=True, position=position, orientation=pose.orientation,
            orientation_confidence=pose.confidence, is_open=openness.is_open,
            open_confidence=openness.confidence, u=pose.pixel[0], v=pose.pixel[1],
            confidence=_hand_confidence(palm_radius, cfg))
        return Detection(observation, "hand", tracked=tracked, candidates=considered, parts=parts, pose=pose,
                         openness=openness)

    def reset(self) -> None:
        """Forget the track (e.g. after a jump in time)."""
        self.tracker.reset()

    def _window(self, prediction: TrackPrediction, step: int, shape: Tuple[int, int]):
        """(coarse window, depth range) around ``prediction``."""
        cam = self.intrinsics
        z = max(float(prediction.position[2]), self.cfg.min_range)
        col, row = cam.project(np.array([prediction.position[0], prediction.position[1], z])) / step
        half_c, half_r = cam.fx * prediction.window / z / step, cam.fy * prediction.window / z / step
        window = (int(np.clip(row - half_r, 0, shape[0])), int(np.clip(col - half_c, 0, shape[1])),
                  int(np.clip(row + half_r + 1, 0, shape[0])), int(np.clip(col + half_c + 1, 0, shape[1])))
        return window, (z - prediction.depth_window, z + prediction.depth_window)

    def _near_prediction(self, candidates: Iterable[HandCandidate], prediction: TrackPrediction,
                         step: int) -> Iterator[HandCandidate]:
        """The ``candidates`` (nearest first, lazily) whose coarse palm centre is within the track's jump limit."""
        cam = self.intrinsics
        for candidate in candidates:
            row, col = candidate.centre
            point = cam.back_project(col * step, row * step, candidate.near)
            if float(np.linalg.norm(point - prediction.position)) <= prediction.max_jump:
                yield candidate

    def _first_hand(self, image, candidates: Iterable[HandCandidate]):
        """((parts, openness, pose, palm radius [m]) of the first hand that holds up at full resolution or None,
        number of palm placements refined). Of the first MAX_REFINED ``candidates``, the learned palm chooser's
        most likely palms are refined first, then each candidate's scored palm."""
        cam, cfg, models = self.intrinsics, self.cfg, self.models
        candidates = iter(candidates)
        tries, taken = [], []
        if models.palm_chooser is not None:
            tries, taken = models.palm_chooser.choose(image, candidates, MAX_REFINED, self.focal, cfg)
        rest = itertools.islice(candidates, MAX_REFINED - len(taken))
        tried = {(t.box, t.centre) for t in tries}  # a scored pick already tried as a likely palm failed once
        untried = [c for c in taken if (c.box, c.centre) not in tried]
        examined = 0
        for candidate in itertools.chain(tries, untried, rest):
            examined += 1
            parts = extract_hand_parts(image, candidate, self.focal, cfg)
            if parts is None:
                continue
            radius = parts.palm_radius_m(self.focal)
            if not cfg.min_palm_radius <= radius <= cfg.max_palm_radius:
                continue
            pose = estimate_palm_pose(parts, cam, cfg)
            openness = classify_openness(parts, pose, cam, cfg)
            if models.openness is not None:
                openness = models.openness.classify(image, openness, pose, radius, self.focal,
                                                    parts.arm_direction)
            return (parts, openness, pose if openness.is_open else fist_pose(pose), radius), examined
        return None, examined
