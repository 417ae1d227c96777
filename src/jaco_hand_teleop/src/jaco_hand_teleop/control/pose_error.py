"""The thesis's configuration error e = t − w (5.29) for poses: position difference and rotation vector."""
import numpy as np
from scipy.spatial.transform import Rotation


def pose_error(target: np.ndarray, current: np.ndarray) -> np.ndarray:
    """6-vector (dx, dy, dz [m], rx, ry, rz [rad]) in the base frame taking the 4x4 pose ``current`` to ``target``:
    the rotation part is the rotation vector of R_target·R_currentᵀ (the angular velocity that, held for 1 s,
    turns the current orientation into the target one)."""
    dp = target[:3, 3] - current[:3, 3]
    dr = Rotation.from_matrix(target[:3, :3] @ current[:3, :3].T).as_rotvec()
    return np.concatenate([dp, dr])
