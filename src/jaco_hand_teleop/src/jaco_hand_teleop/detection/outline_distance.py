"""Distance from each pixel of a silhouette to its outline, treating the image border as open."""
from typing import Tuple

import cv2
import numpy as np


def outline_distance(mask: np.ndarray, open_sides: Tuple[bool, bool, bool, bool], pad: int) -> np.ndarray:
    """Euclidean distance [px] from each pixel of the bool ``mask`` to its nearest outside pixel (float32).

    ``open_sides`` (top, left, bottom, right) mark sides where the mask meets the image border: the silhouette
    is taken to go on ``pad`` [px] beyond them, so that a hand cut by the frame is not measured as thin. A closed
    side gets a one-pixel outside border (a wider one would change no distance)."""
    top, left, bottom, right = (pad if side else 1 for side in open_sides)
    padded = cv2.copyMakeBorder(mask.view(np.uint8), top, bottom, left, right, cv2.BORDER_REPLICATE)
    for side, edge in zip(open_sides, (np.s_[:1, :], np.s_[:, :1], np.s_[-1:, :], np.s_[:, -1:])):
        if not side:
            padded[edge] = 0
    return cv2.distanceTransform(padded, cv2.DIST_L2, 3)[top:top + mask.shape[0], left:left + mask.shape[1]]
