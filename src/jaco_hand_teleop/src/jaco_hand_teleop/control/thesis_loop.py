"""The thesis's Matlab-style discrete control loop (ch. 5.2.2, Fig. 5.3) and its tuning criterion (5.32), for
reproducing Figs. 5.4 and 5.5: e(i) = t − w(i), u(i) = controller(e(i)), q(i+1) = q(i) + J⁺(q(i))·u(i).

The tool configuration error can be formed two ways (the thesis does not say which it used):
``"rotation_vector"`` (consistent with the geometric Jacobian's angular rows) or ``"rpy"`` (difference of
roll-pitch-yaw angles, a common Matlab choice, which the geometric Jacobian does not match)."""
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.control.pose_error import pose_error

ERROR_KINDS = ("rotation_vector", "rpy")


@dataclass(frozen=True)
class LoopTrace:
    """Steps 0..N of one run."""

    q: np.ndarray          # (N+1, dof) [rad]
    positions: np.ndarray  # (N+1, 3) tool position [m]
    errors: np.ndarray     # (N+1, 6) e(i) = t − w(i) as the loop saw it [m, rad]
    true_errors: np.ndarray  # (N+1, 6) the same as position + rotation vector (independent of error_kind)


def configuration_error(target: np.ndarray, current: np.ndarray, kind: str) -> np.ndarray:
    """t − w for 4x4 poses, orientation part per ``kind`` (one of :data:`ERROR_KINDS`)."""
    if kind == "rotation_vector":
        return pose_error(target, current)
    if kind == "rpy":
        d = Rotation.from_matrix(target[:3, :3]).as_euler("xyz") - Rotation.from_matrix(current[:3, :3]).as_euler("xyz")
        return np.concatenate([target[:3, 3] - current[:3, 3], (d + np.pi) % (2.0 * np.pi) - np.pi])
    raise ValueError(f"error kind {kind!r} is not known, use one of " + ", ".join(ERROR_KINDS))


def run_loop(chain, q0: np.ndarray, target: np.ndarray, controller, steps: int,
             error_kind: str = "rotation_vector") -> LoopTrace:
    """``steps`` iterations of the loop from ``q0`` towards the 4x4 ``target``; ``controller`` is reset first."""
    controller.reset()
    q = np.array(q0, float)
    qs, positions, errors, true_errors = [], [], [], []
    for i in range(steps + 1):
        pose = chain.fk(q)
        e = configuration_error(target, pose, error_kind)
        qs.append(q.copy())
        positions.append(pose[:3, 3])
        errors.append(e)
        true_errors.append(pose_error(target, pose))
        if i == steps:
            break
        q = q + np.linalg.pinv(chain.jacobian(q)) @ controller.update(e)
    return LoopTrace(np.array(qs), np.array(positions), np.array(errors), np.array(true_errors))


def thesis_criterion(errors: np.ndarray) -> float:
    """crit(k) = crit(k−1) + 100·k·(t − w(k))(t − w(k))ᵀ summed over k = 1..N (5.32, as printed)."""
    k = np.arange(1, len(errors))
    return float(np.sum(100.0 * k * np.sum(errors[1:] ** 2, axis=1)))


def steps_to_converge(true_errors: np.ndarray, position_tolerance: float = 1e-3,
                      orientation_tolerance: float = 0.01) -> int:
    """First step from which the error stays within tolerance [m, rad] to the end; -1 if it never does."""
    inside = (np.linalg.norm(true_errors[:, :3], axis=1) <= position_tolerance) & \
             (np.linalg.norm(true_errors[:, 3:], axis=1) <= orientation_tolerance)
    if not inside[-1]:
        return -1
    outside = np.flatnonzero(~inside)
    return 0 if outside.size == 0 else int(outside[-1] + 1)
