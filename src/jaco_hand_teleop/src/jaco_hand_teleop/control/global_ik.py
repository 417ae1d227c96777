"""Global position IK for any chain: damped Newton (Levenberg-Marquardt) inside the joint limits from the current
joints first, then from random in-limit seeds until a solution is found or the time budget is spent (TRAC-IK's
idea of restarts under a deadline). Used by the regulator's go-to-pose and by check_arm / bench/bench_ik.py.

Arms with fewer than 6 joints solve the position only. Continuous joints come back as close as possible to the
start joints (the same pose, the shortest joint-space move)."""
import time
from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

from jaco_hand_teleop.control.iterative_ik import random_configuration
from jaco_hand_teleop.control.pose_error import pose_error

FULL_TASK_DOF = 6
STALL_STEPS = 6       # an attempt that has not
STALL_RATIO = 0.5     # ... halved its squared error within this many steps is abandoned


@dataclass(frozen=True)
class GlobalIkSettings:
    """Tolerances and effort of :func:`solve_global_ik`."""

    position_tolerance: float = 1e-3     # [m]
    orientation_tolerance: float = 0.01  # [rad] (ignored for arms under 6 DOF)
    time_budget: float = 0.05            # [s] wall time for all attempts together
    iterations_per_attempt: int = 40     # damped Newton steps from one seed
    orientation_length: float = 0.2      # [m] a rad of orientation error weighs like this many metres
    max_joint_step: float = 0.6          # [rad | m] largest joint change of one step (the step is scaled)


@dataclass(frozen=True)
class GlobalIkResult:
    """What :func:`solve_global_ik` found."""

    q: np.ndarray               # [rad | m] the solution (the best attempt when not converged), within the limits
    converged: bool
    attempts: int               # seeds tried (1 = the start joints were enough)
    iterations: int             # Newton steps over all attempts
    position_error: float       # [m] of ``q``
    orientation_error: float    # [rad] of ``q``
    elapsed: float              # [s]


def _weighted_error(chain, q, target, position_only, length):
    pose, jac = chain.pose_and_jacobian(q)
    e = pose_error(target, pose)
    if position_only:
        return e, e[:3], jac[:3]
    return e, np.concatenate([e[:3], length * e[3:]]), np.vstack([jac[:3], length * jac[3:]])


def _converged(e, position_only, settings) -> bool:
    return bool(np.linalg.norm(e[:3]) <= settings.position_tolerance
                and (position_only or np.linalg.norm(e[3:]) <= settings.orientation_tolerance))


def _limited_step(jw, ew, damping, q, lower, upper):
    """Damped Newton step; joints at a limit that the step would push further out are held and the step is
    solved again with the others (so the limit does not stall the motion of the rest)."""
    free = np.ones(q.size, bool)
    rows = ew.size
    dq = np.zeros(q.size)
    for _ in range(q.size):
        jf = jw[:, free]
        dq_free = jf.T @ np.linalg.solve(jf @ jf.T + damping * np.eye(rows), ew)
        dq[:] = 0.0
        dq[free] = dq_free
        pushing = ((q <= lower) & (dq < 0.0)) | ((q >= upper) & (dq > 0.0))
        if not pushing.any():
            break
        free &= ~pushing
        if not free.any():
            dq[:] = 0.0
            break
    return dq


def _newton(chain, target, seed, settings, position_only, lower, upper):
    """Levenberg-Marquardt from ``seed`` inside the limits: (q, full error, converged, steps). Gives up early when
    the weighted error stops shrinking (a local minimum: another seed is the better use of the time)."""
    q = np.minimum(np.maximum(seed, lower), upper)   # (np.clip is several times slower)
    e, ew, jw = _weighted_error(chain, q, target, position_only, settings.orientation_length)
    cost = float(ew @ ew)
    history = [cost]
    damping = 1e-2
    for step in range(settings.iterations_per_attempt):
        if _converged(e, position_only, settings):
            return q, e, True, step
        dq = _limited_step(jw, ew, damping, q, lower, upper)
        largest = float(np.max(np.abs(dq)))
        if largest > settings.max_joint_step:
            dq *= settings.max_joint_step / largest
        q_new = np.minimum(np.maximum(q + dq, lower), upper)
        e_new, ew_new, jw_new = _weighted_error(chain, q_new, target, position_only, settings.orientation_length)
        cost_new = float(ew_new @ ew_new)
        if cost_new < cost:
            q, e, ew, jw, cost = q_new, e_new, ew_new, jw_new, cost_new
            damping = max(damping * 0.3, 1e-9)
        else:
            damping *= 10.0
            if damping > 1e4:       # no descent direction left inside the limits
                break
        history.append(cost)
        if len(history) > STALL_STEPS and cost > STALL_RATIO * history[-1 - STALL_STEPS]:
            break                   # shrinking by less than a factor STALL_RATIO per STALL_STEPS steps
    return q, e, _converged(e, position_only, settings), step + 1


def nearest_equivalent(q: np.ndarray, reference: np.ndarray, continuous: np.ndarray) -> np.ndarray:
    """``q`` with each continuous joint moved by whole turns to lie within pi of ``reference`` [rad]."""
    q = np.array(q, float)
    wrap = np.asarray(continuous, bool)
    q[wrap] = reference[wrap] + (q[wrap] - reference[wrap] + np.pi) % (2.0 * np.pi) - np.pi
    return q


def solve_global_ik(chain, target: np.ndarray, start: np.ndarray, settings: GlobalIkSettings,
                    rng: np.random.Generator, clock: Callable[[], float] = time.perf_counter,
                    max_attempts: Optional[int] = None) -> GlobalIkResult:
    """Joints [rad | m] that put the tip of ``chain`` at the 4x4 ``target`` (base frame), inside the joint limits,
    tried from ``start`` first, then from random seeds drawn with ``rng`` until ``settings.time_budget`` [s] (read
    from ``clock``) or ``max_attempts`` runs out."""
    began = clock()
    position_only = chain.dof < FULL_TASK_DOF
    start = np.asarray(start, float)
    lower, upper = np.asarray(chain.lower, float), np.asarray(chain.upper, float)
    best_q, best_e, best_cost = None, None, np.inf
    attempts = iterations = 0
    seed = start
    while True:
        attempts += 1
        q, e, converged, steps = _newton(chain, target, seed, settings, position_only, lower, upper)
        iterations += steps
        cost = float(np.linalg.norm(e[:3]) + (0.0 if position_only else settings.orientation_length
                                              * np.linalg.norm(e[3:])))
        if converged or cost < best_cost:
            best_q, best_e, best_cost = q, e, cost
        out_of_time = clock() - began >= settings.time_budget
        if converged or out_of_time or (max_attempts is not None and attempts >= max_attempts):
            break
        seed = random_configuration(chain, rng)
    q = nearest_equivalent(best_q, start, chain.continuous)
    return GlobalIkResult(q, bool(converged), attempts, iterations, float(np.linalg.norm(best_e[:3])),
                          float(np.linalg.norm(best_e[3:])), clock() - began)
