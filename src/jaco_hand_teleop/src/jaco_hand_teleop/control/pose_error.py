"""The thesis's configuration error e = t − w (5.29) for poses: position difference and rotation vector."""
import numpy as np

NEAR_HALF_TURN = 1e-6   # [1] 1 + cos(angle) below this: the rotation axis comes from the symmetric part


def rotation_vector(rotation: np.ndarray) -> np.ndarray:
    """Rotation vector [rad] (axis times angle in [0, pi]) of the 3x3 rotation matrix ``rotation``."""
    r = rotation
    cosine = min(max(0.5 * (r[0, 0] + r[1, 1] + r[2, 2] - 1.0), -1.0), 1.0)
    skew = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    if 1.0 + cosine > NEAR_HALF_TURN:
        sine = 0.5 * float(np.sqrt(skew @ skew))
        angle = float(np.arctan2(sine, cosine))
        return skew * (0.5 if sine < 1e-12 else 0.5 * angle / sine)   # small angles: the skew part itself
    # near a half turn: R ≈ 2 a aᵀ − I; take the axis from the largest diagonal entry, its sign from the skew part
    outer = 0.5 * (r + r.T + (1.0 - cosine) * np.eye(3) - (1.0 + cosine) * np.eye(3)) / (1.0 - cosine)
    i = int(np.argmax(np.diag(outer)))
    axis = outer[:, i] / np.sqrt(outer[i, i])
    if axis @ skew < 0.0:
        axis = -axis
    return axis * float(np.arccos(cosine))


def pose_error(target: np.ndarray, current: np.ndarray) -> np.ndarray:
    """6-vector (dx, dy, dz [m], rx, ry, rz [rad]) in the base frame taking the 4x4 pose ``current`` to ``target``:
    the rotation part is the rotation vector of R_target·R_currentᵀ (the angular velocity that, held for 1 s,
    turns the current orientation into the target one)."""
    error = np.empty(6)
    error[:3] = target[:3, 3] - current[:3, 3]
    error[3:] = rotation_vector(target[:3, :3] @ current[:3, :3].T)
    return error
