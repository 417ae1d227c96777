"""Velocity inverse kinematics: singular-value-filtered least squares on the chain Jacobian, one SVD per solve.

- Task: the 6-D twist for arms with >= 6 joints, the 3-D linear velocity (position only) for 3-5 joints. Angular
  rows are weighted by ``orientation_length`` [m] so that singular values compare like with like.
- Rank: only the task's actual rank counts (a planar chain's position task has rank 2 everywhere). Singular values
  below ``RANK_TOLERANCE`` of the largest are structural zeros: those task directions are unreachable and dropped.
- Singularities: ``manipulability`` is the smallest in-rank singular value over the largest [0..1]. Each
  direction whose relative singular value r falls below ``singular_band`` is damped, with a damping that rises
  smoothly from 0 at the band edge to ``damping_max`` (relative to the largest singular value) at r = 0: the
  well-conditioned directions are followed exactly, the weak one less, and there is never a stop, so the arm can
  always move on or away.
- Joint position bounds (from :func:`motion_limits.stopping_bounds`): a joint whose solution exceeds its bound is
  held at the bound and the task is re-solved with the other joints (the only case with a second SVD).
- Redundant arms (more joints than the task's rank): the null space moves joints towards the middle of their range.
- Joint velocity limits: the whole vector is scaled, so the direction is kept.
"""
from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np

from jaco_hand_teleop.control.motion_limits import scale_to_velocity_limits

RANK_TOLERANCE = 1e-6     # [1] relative singular value below which a task direction is structurally unreachable


@dataclass(frozen=True)
class VelocityIkSettings:
    """Tuning of :func:`solve_velocity_ik`; values come from RegulatorConfig.ik_settings() (declared there once)."""

    orientation_length: float         # [m] a rad/s of tool rotation weighs as much as this many m/s
    singular_band: float              # [1] relative singular value below which a direction is damped
    damping_max: float                # [1] damping at a zero singular value, relative to the largest one
    null_space_gain: float            # [rad/s] joint centring speed at a limit (redundant arms only)


@dataclass(frozen=True)
class VelocityIkResult:
    """What :func:`solve_velocity_ik` decided."""

    joint_velocity: np.ndarray        # [rad/s | m/s]
    manipulability: float             # [0..1] smallest over largest in-rank singular value, 1 = isotropic
    followed: float                   # [0..1] part of the reachable task the damping kept, 1 = undamped
    blocked_joints: Tuple[int, ...]   # joints held at their position bound
    velocity_scale: float             # [0..1] factor applied to respect the joint velocity limits


def task_jacobian(jacobian: np.ndarray, position_only: bool, orientation_length: float) -> np.ndarray:
    """The rows of the 6 x n ``jacobian`` the task uses, angular rows weighted by ``orientation_length`` [m]."""
    if position_only:
        return jacobian[:3]
    weighted = jacobian.copy()
    weighted[3:] *= orientation_length
    return weighted


def decompose(task_jac: np.ndarray):
    """(U, s, Vᵀ) of the task Jacobian, reduced: the one SVD of a step."""
    return np.linalg.svd(task_jac, full_matrices=False)


def structural_rank(singular_values: np.ndarray) -> int:
    """Number of singular values above ``RANK_TOLERANCE`` of the largest."""
    s = singular_values
    return int(np.count_nonzero(s > RANK_TOLERANCE * s[0])) if s.size and s[0] > 0.0 else 0


def task_rank(chain, position_only: bool, orientation_length: float, samples: int = 16) -> int:
    """The task's actual rank for ``chain``: the largest structural rank over random in-limit configurations
    (seeded, so always the same); a singular configuration alone does not lower it."""
    rng = np.random.default_rng(0)
    lower = np.where(np.isfinite(chain.lower), chain.lower, -np.pi)
    upper = np.where(np.isfinite(chain.upper), chain.upper, np.pi)
    return max(structural_rank(np.linalg.svd(task_jacobian(chain.jacobian(rng.uniform(lower, upper)), position_only,
                                                           orientation_length), compute_uv=False))
               for _ in range(samples))


def manipulability(singular_values: np.ndarray, rank: int) -> float:
    """Smallest in-rank singular value over the largest [0..1] (0 for J = 0)."""
    s = singular_values
    return float(s[rank - 1] / s[0]) if rank > 0 and s[0] > 0.0 else 0.0


def inverse_condition(task_jac: np.ndarray) -> float:
    """:func:`manipulability` of ``task_jac`` on its structural rank at this configuration."""
    s = np.linalg.svd(task_jac, compute_uv=False)
    return manipulability(s, structural_rank(s))


def _centring(q: np.ndarray, lower: np.ndarray, upper: np.ndarray, gain: float) -> np.ndarray:
    """Joint velocity [rad/s] towards the middle of each finite range, ``gain`` at a limit."""
    finite = np.isfinite(lower) & np.isfinite(upper)
    centring = np.zeros(q.size)
    half = 0.5 * (upper[finite] - lower[finite])
    centring[finite] = -gain * (q[finite] - 0.5 * (upper[finite] + lower[finite])) / half
    return centring


def _filtered_solve(u: np.ndarray, s: np.ndarray, vt: np.ndarray, task: np.ndarray, rank: int, largest: float,
                    settings: VelocityIkSettings):
    """(joint velocity, kept part s·gain per direction (None: all 1), task coordinates) of the damped solve on the
    first ``rank``
    singular directions; the damping of a direction rises smoothly as its singular value falls below
    ``singular_band``·``largest`` (the largest singular value of the whole task)."""
    s_r = s[:rank]
    coordinates = task @ u[:, :rank]
    if s_r[-1] >= settings.singular_band * largest:     # nothing in the band: the exact pseudo-inverse
        return (coordinates / s_r) @ vt[:rank], None, coordinates
    relative = s_r / largest
    damping_sq = (settings.damping_max * largest) ** 2 * np.maximum(1.0 - (relative / settings.singular_band) ** 2,
                                                                    0.0)
    gain = s_r / (s_r * s_r + damping_sq)                # [rad/s per task unit] along each singular direction
    return (gain * coordinates) @ vt[:rank], s_r * gain, coordinates


def _null_space_part(vt_r: np.ndarray, kept: np.ndarray, centring: np.ndarray) -> np.ndarray:
    """``centring`` minus what of it the solve would turn into task motion: (I − J⁺J)·centring."""
    along = vt_r @ centring
    return centring - (along if kept is None else kept * along) @ vt_r


def solve_velocity_ik(jacobian: np.ndarray, q: np.ndarray, twist: np.ndarray, lower: np.ndarray, upper: np.ndarray,
                      lowest: np.ndarray, highest: np.ndarray, velocity_limits: np.ndarray,
                      settings: VelocityIkSettings, rank: Optional[int] = None, svd=None) -> VelocityIkResult:
    """Joint velocity [rad/s] realising ``twist`` (6: vx, vy, vz [m/s], wx, wy, wz [rad/s] in the base frame; or 3:
    linear only, the position-only task) at joint position ``q`` with the 6 x n ``jacobian``.

    ``lower``/``upper`` [rad] are the joint limits (for the centring), ``lowest``/``highest`` [rad/s] the position
    bounds on each joint velocity (each containing 0), ``velocity_limits`` [rad/s] the joint speed limits. ``rank``
    is the task's actual rank (:func:`task_rank`; default: the structural rank here) and ``svd`` the result of
    :func:`decompose` on the task Jacobian when the caller already has it."""
    position_only = twist.size == 3
    length = settings.orientation_length
    jt = task_jacobian(jacobian, position_only, length) if svd is None else None
    task = twist.copy()
    task[3:] *= length
    u, s, vt = decompose(jt) if svd is None else svd
    r = structural_rank(s) if rank is None else min(rank, s.size)
    measure = manipulability(s, r)
    n = q.size
    if r == 0:
        return VelocityIkResult(np.zeros(n), 0.0, 0.0, (), 1.0)
    qdot, kept, coordinates = _filtered_solve(u, s, vt, task, r, s[0], settings)
    followed = 1.0
    if kept is not None:
        reachable = float(np.sqrt(coordinates @ coordinates))
        followed = float(np.sqrt((kept * coordinates) @ (kept * coordinates))) / reachable if reachable > 0.0 else 1.0
    redundant = n > r and settings.null_space_gain > 0.0
    centring = _centring(q, lower, upper, settings.null_space_gain) if redundant else None
    if redundant:
        qdot += _null_space_part(vt[:r], kept, centring)
    held, blocked = np.zeros(n, bool), ()
    for _ in range(n):      # rare: a joint at its bound; the task is re-solved (one more SVD) without it
        over = (qdot > highest) | (qdot < lowest)
        over &= ~held
        if not over.any():
            break
        held |= over
        qdot[over] = np.minimum(np.maximum(qdot[over], lowest[over]), highest[over])
        free = ~held
        if not free.any():
            break
        jt = task_jacobian(jacobian, position_only, length) if jt is None else jt
        uf, sf, vtf = decompose(jt[:, free])
        rf = min(r, int(np.count_nonzero(sf > RANK_TOLERANCE * s[0])))
        qdot_free, kept_free, _ = _filtered_solve(uf, sf, vtf, task - jt[:, held] @ qdot[held], rf, s[0], settings)
        if redundant and free.sum() > rf:
            qdot_free += _null_space_part(vtf[:rf], kept_free, centring[free])
        qdot[free] = qdot_free
    if held.any():
        qdot = np.minimum(np.maximum(qdot, lowest), highest)
        blocked = tuple(int(i) for i in np.flatnonzero(held))
    qdot, velocity_scale = scale_to_velocity_limits(qdot, velocity_limits)
    if not np.all(np.isfinite(qdot)):
        qdot = np.zeros(n)
    return VelocityIkResult(qdot, measure, followed, blocked, velocity_scale)
