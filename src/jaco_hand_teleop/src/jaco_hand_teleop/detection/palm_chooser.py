"""The learned choice of the palm: the candidates' width maxima (:mod:`palm_choice`'s hypotheses) ranked by how
likely each is the palm centre, judged by a boosted-tree model from the scored cues and the depth around it."""
from dataclasses import replace
import itertools
from typing import Iterator, List, Tuple

import numpy as np

from jaco_hand_teleop.detection.boosted_trees import BoostedTrees
from jaco_hand_teleop.detection.candidate_segmentation import HandCandidate
from jaco_hand_teleop.detection.depth_context import OFF_IMAGE, context_names, relative_depth, ring_samples
from jaco_hand_teleop.detection.depth_image import DepthImage
from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.palm_choice import choice_weights

MIN_PROBABILITY = 0.2  # less likely hypotheses are not tried (the scored choice still is)
MAX_TRIES = 3          # most likely hypotheses refined before the scored choices
CONFIDENT = 0.6        # a candidate with a hypothesis this likely ends the search for more candidates

CUE_NAMES = ("candidate_index", "prior_pick", "behind_nearest", "below_top", "radius", "score", "score_gap",
             "score_rank", "candidate_near", "depth", "candidate_area", "hypotheses")
FEATURE_NAMES = CUE_NAMES + context_names("depth") + context_names("member")


def hypothesis_features(image: DepthImage, candidate: HandCandidate, index: int, focal: float,
                        cfg: DetectorConfig) -> np.ndarray:
    """One row of FEATURE_NAMES per palm hypothesis of the ``index``-th (nearest first) ``candidate`` in the
    coarse ``image``, for a camera of focal length ``focal`` [px]: the scored cues ([m], [score]) and, on rings
    around the hypothesis turned towards the candidate's arm, the depth relative to it [m] and whether the sample is on the candidate (1/0,
    OFF_IMAGE beyond the image border)."""
    hyp = candidate.hypotheses
    count = hyp.rows.size
    depth = image.coarse[hyp.rows, hyp.cols].astype(np.float64)
    depth = np.where(depth > 0, depth, candidate.near)
    coarse_focal = focal / image.step
    samples = ring_samples(hyp.rows, hyp.cols, depth, coarse_focal, image.coarse.shape, candidate.arm_direction)
    rows, cols, inside = samples
    box = candidate.box
    in_box = (rows >= box[0]) & (rows < box[2]) & (cols >= box[1]) & (cols < box[3])
    member = in_box & candidate.mask[np.clip(rows - box[0], 0, candidate.mask.shape[0] - 1),
                                     np.clip(cols - box[1], 0, candidate.mask.shape[1] - 1)]
    score = hyp.cues @ choice_weights(cfg)
    rank = np.argsort(np.argsort(-score, kind="stable"), kind="stable")
    cues = np.column_stack([np.full(count, index), hyp.cues, hyp.radii * depth / coarse_focal, score,
                            score - score.max(), rank, np.full(count, candidate.near), depth,
                            np.full(count, candidate.area), np.full(count, count)])
    return np.hstack([cues, relative_depth(image.coarse, samples, depth),
                      np.where(inside, member, OFF_IMAGE)])


def recentred(candidate: HandCandidate, hypothesis: int) -> HandCandidate:
    """``candidate`` with its palm at its ``hypothesis``-th width maximum."""
    hyp = candidate.hypotheses
    return replace(candidate, centre=(int(hyp.rows[hypothesis]), int(hyp.cols[hypothesis])),
                   radius_px=float(hyp.radii[hypothesis]))


class PalmChooser:
    """Ranks palm hypotheses with a :class:`BoostedTrees` model over FEATURE_NAMES
    (bench/train_detector_models.py fits it)."""

    def __init__(self, model: BoostedTrees):
        self.model = model

    def choose(self, image: DepthImage, candidates: Iterator[HandCandidate], limit: int, focal: float,
               cfg: DetectorConfig) -> Tuple[List[HandCandidate], List[HandCandidate]]:
        """(tries, taken): ``candidates`` are taken from the iterator (nearest first, at most ``limit``) until one
        has a hypothesis of at least CONFIDENT probability; tries are the taken candidates re-centred on their
        MAX_TRIES most likely palm hypotheses of at least MIN_PROBABILITY, most likely first (possibly none)."""
        taken, probabilities = [], []
        for index, candidate in enumerate(itertools.islice(candidates, limit)):
            taken.append(candidate)
            probabilities.append(self.model.probability(hypothesis_features(image, candidate, index, focal, cfg)))
            if probabilities[-1].max() >= CONFIDENT:
                break
        if not taken:
            return [], []
        owners = [(i, j) for i, p in enumerate(probabilities) for j in range(p.size)]
        probability = np.concatenate(probabilities)
        best = [k for k in np.argsort(-probability, kind="stable")[:MAX_TRIES] if probability[k] >= MIN_PROBABILITY]
        return [recentred(taken[owners[k][0]], owners[k][1]) for k in best], taken
