"""Distance from each pixel of a silhouette to its outline, treating the image border as open."""
from typing import Tuple

import cv2
import numpy as np


def outline_distance(mask: np.ndarray, open_sides: Tuple[bool, bool, bool, bool], pad: int) -> np.ndarray:
    """Euclidean distance [px] from each pixel of the bool ``mask`` to its nearest outside pixel (float32).

    ``open_sides`` (top, left, bottom, right) mark sides where the mask meets the image border: the silhouette
    is taken to go on ``pad`` [px] beyond them, so that a hand cut by the frame is not measured as thin."""
    padded = cv2.copyMakeBorder(mask.view(np.uint8), pad, pad, pad, pad, cv2.BORDER_REPLICATE)
    top, left, bottom, right = open_sides
    if not top:
        padded[:pad, :] = 0
    if not left:
        padded[:, :pad] = 0
    if not bottom:
        padded[-pad:, :] = 0
    if not right:
        padded[:, -pad:] = 0
    return cv2.distanceTransform(padded, cv2.DIST_L2, 3)[pad:pad + mask.shape[0], pad:pad + mask.shape[1]]
