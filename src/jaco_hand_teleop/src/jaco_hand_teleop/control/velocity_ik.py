"""Velocity inverse kinematics: damped least squares on the chain Jacobian, safe near singularities and limits.

- Task: the 6-D twist for arms with >= 6 joints, the 3-D linear velocity (position only) for 3-5 joints. Angular
  rows are weighted by ``orientation_length`` [m] so that the condition number compares like with like.
- Singularities: ``manipulability`` is the inverse condition number of the task Jacobian [0..1]. Below
  ``singular_slow`` a one-step probe tells whether the solution moves *towards* the singularity (the measure
  falls); only then the damping rises to ``damping_max`` and the speed is scaled down linearly to zero at
  ``singular_stop``. Moving away is never slowed (only the tiny always-on ``regularization`` applies).
- Joint limits: a joint within ``joint_limit_margin`` [rad] of a limit whose velocity points outwards is locked
  and the task is re-solved with the other joints (motion inwards stays free).
- Redundant arms (more joints than task rows): the null space moves joints towards the middle of their range.
- Joint velocity limits: the whole vector is scaled, so the direction is kept.
"""
from dataclasses import dataclass
from typing import Callable, Optional, Tuple

import numpy as np

from jaco_hand_teleop.control.motion_limits import outward_at_margin, scale_to_velocity_limits


@dataclass(frozen=True)
class VelocityIkSettings:
    """Tuning of :func:`solve_velocity_ik`; values come from RegulatorConfig.ik_settings() (declared there once)."""

    orientation_length: float         # [m] a rad/s of tool rotation weighs as much as this many m/s
    regularization: float             # [m/s] always-on damping that keeps the solve finite
    damping_max: float                # [m/s] damping at singular_stop when moving towards a singularity
    singular_slow: float              # [1] inverse condition number below which motion towards it slows
    singular_stop: float              # [1] inverse condition number at which motion towards it stops
    joint_limit_margin: float         # [rad | m]
    null_space_gain: float            # [rad/s] joint centring speed at a limit (redundant arms only)
    probe_step: float = 1e-3          # [rad] joint-space step of the direction probe


@dataclass(frozen=True)
class VelocityIkResult:
    """What :func:`solve_velocity_ik` decided."""

    joint_velocity: np.ndarray        # [rad/s | m/s]
    manipulability: float             # [0..1] inverse condition number of the task Jacobian, 1 = isotropic
    singularity_scale: float          # [0..1] speed factor applied for a singularity, 1 = not slowed
    towards_singularity: bool         # the unslowed solution lowered the manipulability
    blocked_joints: Tuple[int, ...]   # joints locked at their limit margin
    velocity_scale: float             # [0..1] factor applied to respect the joint velocity limits


def task_jacobian(jacobian: np.ndarray, position_only: bool, orientation_length: float) -> np.ndarray:
    """The rows of the 6 x n ``jacobian`` the task uses, angular rows weighted by ``orientation_length`` [m]."""
    if position_only:
        return jacobian[:3]
    return np.vstack([jacobian[:3], orientation_length * jacobian[3:]])


def inverse_condition(jacobian: np.ndarray) -> float:
    """Smallest over largest singular value [0..1] (0 when the rows outnumber the columns or J = 0)."""
    rows, cols = jacobian.shape
    if cols < rows:
        return 0.0
    s = np.linalg.svd(jacobian, compute_uv=False)
    return float(s[-1] / s[0]) if s[0] > 0.0 else 0.0


def _damped_solve(jac: np.ndarray, task: np.ndarray, free: np.ndarray, damping: float, q: np.ndarray,
                  lower: np.ndarray, upper: np.ndarray, null_space_gain: float) -> np.ndarray:
    """Damped least-squares joint velocity using only the ``free`` joints, plus joint centring in the null space."""
    jf = jac[:, free]
    rows = jf.shape[0]
    inverse = jf.T @ np.linalg.inv(jf @ jf.T + damping * damping * np.eye(rows))
    qdot = np.zeros(jac.shape[1])
    qdot_free = inverse @ task
    if jf.shape[1] > rows and null_space_gain > 0.0:
        qf, lo, hi = q[free], lower[free], upper[free]
        finite = np.isfinite(lo) & np.isfinite(hi)
        centring = np.zeros_like(qf)
        half = 0.5 * (hi[finite] - lo[finite])
        centring[finite] = -null_space_gain * (qf[finite] - 0.5 * (hi[finite] + lo[finite])) / half
        qdot_free = qdot_free + (np.eye(jf.shape[1]) - inverse @ jf) @ centring
    qdot[free] = qdot_free
    return qdot


def solve_velocity_ik(jacobian_of: Callable[[np.ndarray], np.ndarray], q: np.ndarray, twist: np.ndarray,
                      lower: np.ndarray, upper: np.ndarray, velocity_limits: np.ndarray,
                      settings: VelocityIkSettings, jacobian: Optional[np.ndarray] = None) -> VelocityIkResult:
    """Joint velocity [rad/s] realising ``twist`` (6: vx, vy, vz [m/s], wx, wy, wz [rad/s] in the base frame; or 3:
    linear only, the position-only task) at joint position ``q``; ``jacobian_of(q)`` gives the 6 x n Jacobian
    (``jacobian``, when given, is its value at ``q``, saving one evaluation)."""
    q, twist = np.asarray(q, float), np.asarray(twist, float)
    lower, upper = np.asarray(lower, float), np.asarray(upper, float)
    position_only = twist.size == 3
    length = settings.orientation_length
    jac = task_jacobian(np.asarray(jacobian_of(q) if jacobian is None else jacobian, float), position_only, length)
    task = twist if position_only else np.concatenate([twist[:3], length * twist[3:]])
    manipulability = inverse_condition(jac)
    free = np.ones(q.size, bool)

    def solve(damping: float) -> np.ndarray:
        """Solve, locking joints that would leave through their margin until none does."""
        for _ in range(q.size):
            qdot = _damped_solve(jac, task, free, damping, q, lower, upper, settings.null_space_gain)
            leaving = outward_at_margin(q, qdot, lower, upper, settings.joint_limit_margin) & free
            if not leaving.any():
                return qdot
            free[leaving] = False
            if not free.any():
                break
        return np.zeros(q.size)

    qdot = solve(settings.regularization)
    towards, scale = False, 1.0
    speed = float(np.linalg.norm(qdot))
    if manipulability < settings.singular_slow and speed > 0.0:
        probe = q + settings.probe_step * qdot / speed
        probe_jac = task_jacobian(np.asarray(jacobian_of(probe), float), position_only, length)
        towards = inverse_condition(probe_jac) < manipulability
        if towards:
            scale = min(max((manipulability - settings.singular_stop)
                            / (settings.singular_slow - settings.singular_stop), 0.0), 1.0)
            damping = settings.regularization + (settings.damping_max - settings.regularization) * (1.0 - scale)
            qdot = solve(damping) * scale
    qdot, velocity_scale = scale_to_velocity_limits(qdot, velocity_limits)
    if not np.all(np.isfinite(qdot)):
        qdot = np.zeros(q.size)
    return VelocityIkResult(qdot, manipulability, scale, towards, tuple(int(i) for i in np.flatnonzero(~free)),
                            velocity_scale)
