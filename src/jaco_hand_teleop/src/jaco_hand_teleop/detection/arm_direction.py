"""Which way the arm leaves a hand candidate's silhouette, found from the silhouette itself: towards where it runs
out of the image (any side: the arm entering from the top, the sides or the bottom), else straight down (the
arm then goes on to a body in view below the raised hand). The candidate search asks only for silhouettes that
stand free (not a depth band cut out of a body in view, whose arm goes down to it: there the border is more
often where the fingers leave the image). Tried on the rolled synthetic world and not kept
(each moved more palms onto the arm than the border alone; see docs/detector.md): where a depth band cut the
silhouette from the body, the direction to the rest of that body, outline pixels bordering a surface just
behind, the direction in which the silhouette's depth grows, and the silhouette's nearest part as the hand."""
from typing import Optional, Tuple

import numpy as np

DOWN = (1.0, 0.0)           # (row, col) unit direction straight down the image
MIN_CONCENTRATION = 0.7     # [0..1] mean resultant length of the directions to the border pixels: below it the
                            # border runs on both sides of the silhouette and tells nothing


def _towards(pixels: np.ndarray, centroid: np.ndarray) -> Optional[Tuple[float, float]]:
    """Unit (row, col) mean direction from ``centroid`` to the ``pixels`` (bool mask) when they lie on one side
    of it (mean resultant length of the unit directions >= MIN_CONCENTRATION), else None."""
    r, c = np.nonzero(pixels)
    offsets = np.column_stack([r - centroid[0], c - centroid[1]])
    norms = np.linalg.norm(offsets, axis=1)
    offsets, norms = offsets[norms > 0], norms[norms > 0]
    if norms.size == 0:
        return None
    mean = (offsets / norms[:, None]).mean(axis=0)
    length = float(np.linalg.norm(mean))
    return (float(mean[0] / length), float(mean[1] / length)) if length >= MIN_CONCENTRATION else None


def arm_direction(mask: np.ndarray, open_sides: Tuple[bool, bool, bool, bool],
                  widest: Tuple[int, int]) -> Tuple[float, float]:
    """Unit (row, col) direction from the silhouette ``mask`` (bool) towards its arm: towards the mask's pixels
    on the image border (``open_sides`` (top, left, bottom, right): the sides of the mask's box that are the
    image border) when they lie on one side of its centroid and its ``widest`` place (row, col [px]: the palm,
    or the palm cut by the border with the fingers out of view) lies on the other side; else DOWN."""
    rows, cols = np.nonzero(mask)
    if rows.size == 0:
        return DOWN
    centroid = np.array([rows.mean(), cols.mean()])
    border = np.zeros(mask.shape, bool)
    for side, edge in zip(open_sides, (np.s_[:1, :], np.s_[:, :1], np.s_[-1:, :], np.s_[:, -1:])):
        if side:
            border[edge] = mask[edge]
    found = _towards(border, centroid) if border.any() else None
    if found is None or float(np.dot(np.asarray(widest, float) - centroid, found)) > 0:
        return DOWN   # no one-sided border, or the hand itself is cut by it
    return found
