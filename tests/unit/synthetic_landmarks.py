"""A flat synthetic hand as 21 MediaPipe-numbered landmarks at a known pose, for the landmark geometry tests.

Palm frame: x from the wrist towards the middle finger, z the palm normal (out of the palm), y = z x x. A right
hand's index finger lies on the palm frame's -y side (thumb side), a left hand's on +y."""
import numpy as np

PALM = 0.09        # [m] wrist to middle-finger MCP
MCP_Y = (-0.025, 0.0, 0.02, 0.038)   # [m] index, middle, ring, little MCP across the palm (right hand)
MCP_X = (0.085, PALM, 0.085, 0.075)  # [m] along the palm
PHALANGES = (0.045, 0.025, 0.022)    # [m] MCP->PIP, PIP->DIP, DIP->tip


def palm_frame_points(is_open: bool, right_hand: bool = True) -> np.ndarray:
    """(21, 3) [m] landmarks in the palm frame, wrist at the origin; a fist curls the fingers towards +z."""
    points = np.zeros((21, 3))
    points[1:5] = [(0.02, -0.03, 0.0), (0.035, -0.05, 0.0), (0.05, -0.065, 0.0), (0.065, -0.075, 0.0)]  # thumb
    for finger, (x, y) in enumerate(zip(MCP_X, MCP_Y)):
        base = 5 + 4 * finger
        points[base] = (x, y, 0.0)
        if is_open:
            for j, step in enumerate(np.cumsum(PHALANGES)):
                points[base + 1 + j] = (x + step, y, 0.0)
        else:  # PIP forwards, DIP above the PIP towards the palm side, tip back above the MCP
            points[base + 1] = (x + PHALANGES[0], y, 0.0)
            points[base + 2] = (x + PHALANGES[0], y, PHALANGES[1])
            points[base + 3] = (x + PHALANGES[0] - PHALANGES[2], y, PHALANGES[1])
    if not right_hand:
        points[:, 1] *= -1.0
    return points


def hand_in_camera(rotation: np.ndarray, wrist: np.ndarray, is_open: bool, right_hand: bool = True) -> np.ndarray:
    """(21, 3) [m] landmarks in the optical frame for the palm frame ``rotation`` (3x3, columns x y z) with the
    wrist at ``wrist`` [m]."""
    return palm_frame_points(is_open, right_hand) @ np.asarray(rotation).T + np.asarray(wrist, float)


def palm_centre_of(rotation: np.ndarray, wrist: np.ndarray, right_hand: bool = True) -> np.ndarray:
    """[m] the palm centre the geometry defines (halfway from the wrist to the mean finger MCP), optical frame."""
    mean_mcp = np.array([np.mean(MCP_X), np.mean(MCP_Y) * (1.0 if right_hand else -1.0), 0.0])
    return np.asarray(wrist, float) + np.asarray(rotation) @ (0.5 * mean_mcp)
