"""Scored palm choice on drawn silhouettes: the expected palm follows from the drawing, not from the code."""
import cv2
import numpy as np

from jaco_hand_teleop.detection.detector_config import DetectorConfig
from jaco_hand_teleop.detection.palm_choice import palm_hypotheses, palm_peak, width_maxima

METRES_PER_PX = 0.01  # [m] every pixel, at 1 m depth (length scale 0.01 m per px per m)


def _radius_and_size(mask, depth):
    """Inscribed radius [m], pixel size [m] and depth [m] of a drawn silhouette."""
    dist = cv2.distanceTransform(mask.astype(np.uint8), cv2.DIST_L2, 3)
    depth = np.where(mask, depth, 0).astype(np.float32)
    size = depth * np.float32(METRES_PER_PX)
    return dist * size, size, depth


def _disc(shape, centre, radius_px):
    rows, cols = np.ogrid[:shape[0], :shape[1]]
    return (rows - centre[0]) ** 2 + (cols - centre[1]) ** 2 <= radius_px ** 2


def test_width_maxima_finds_each_disc_once_widest_first():
    mask = _disc((80, 80), (20, 20), 5) | _disc((80, 80), (55, 50), 8)
    radius, size, _ = _radius_and_size(mask, np.ones((80, 80)))
    peaks = width_maxima(radius, size, 0.03)
    assert [tuple(p) for p in peaks] == [(55, 50), (20, 20)]


def test_the_raised_nearer_hand_wins_over_a_wider_upper_arm_behind_it():
    shape = (120, 60)
    hand = _disc(shape, (20, 30), 4)                 # 4 cm palm radius at the top
    arm = np.zeros(shape, bool)
    arm[20:110, 27:34] = True                        # forearm, thinner than the palm
    upper = _disc(shape, (95, 30), 5)                 # upper arm: wider, farther, lower
    depth = np.where(upper & ~hand, 1.25, 1.0)
    radius, size, depth = _radius_and_size(hand | arm | upper, depth)
    cfg = DetectorConfig(arm_prior="none")          # no arm prior: the widest point alone would be the upper arm
    assert divmod(int(np.argmax(radius)), shape[1])[0] > 80
    row, col = palm_peak(palm_hypotheses(radius, size, depth, cfg), cfg)
    assert abs(row - 20) <= 1 and abs(col - 30) <= 1


def test_without_score_weights_the_arm_prior_decides():
    shape = (120, 60)
    mask = _disc(shape, (20, 30), 4) | _disc(shape, (90, 30), 5)
    mask[20:90, 28:33] = True
    radius, size, depth = _radius_and_size(mask, np.ones(shape))
    cfg = DetectorConfig(palm_choice_depth=0.0, palm_choice_height=0.0, thick_radius=0.03)
    row, _ = palm_peak(palm_hypotheses(radius, size, depth, cfg), cfg)
    assert abs(row - 20) <= 1                        # the topmost thick part, though the lower disc is wider
