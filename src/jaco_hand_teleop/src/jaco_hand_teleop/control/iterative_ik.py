"""The regulator's velocity IK used as an iterative position solver (the thesis's loop, Fig. 5.3, with unit gain):
q <- q + IK(e), e = t − w, until the tool is within tolerance. Used by check_arm and bench/bench_ik.py."""
from dataclasses import dataclass

import numpy as np

from jaco_hand_teleop.control.pose_error import pose_error
from jaco_hand_teleop.control.velocity_ik import VelocityIkSettings, solve_velocity_ik

FULL_TASK_DOF = 6


@dataclass(frozen=True)
class IterativeIkResult:
    """Outcome of :func:`solve_pose_iteratively`."""

    q: np.ndarray               # [rad] final joint vector
    converged: bool
    steps: int                  # IK steps taken
    position_error: float       # [m]
    orientation_error: float    # [rad] (not part of the criterion for arms under 6 DOF)


def random_configuration(chain, rng: np.random.Generator) -> np.ndarray:
    """A uniformly random in-limit joint vector [rad]; continuous joints in [-pi, pi)."""
    lower = np.where(np.isfinite(chain.lower), chain.lower, -np.pi)
    upper = np.where(np.isfinite(chain.upper), chain.upper, np.pi)
    return rng.uniform(lower, upper)


def solve_pose_iteratively(chain, target: np.ndarray, q0: np.ndarray, settings: VelocityIkSettings,
                           max_steps: int = 200, max_joint_step: float = 0.2, position_tolerance: float = 1e-3,
                           orientation_tolerance: float = 0.01, stall_steps: int = 30) -> IterativeIkResult:
    """Drive ``chain`` from ``q0`` to the 4x4 ``target`` (position only for arms under 6 DOF); each step moves
    each joint at most ``max_joint_step`` [rad] (the whole step is scaled) and stays within the joint limits.
    Gives up after ``max_steps``, or when the error has not shrunk by 1 % over ``stall_steps`` steps."""
    position_only = chain.dof < FULL_TASK_DOF
    q = np.array(q0, float)
    step_limits = np.full(chain.dof, float(max_joint_step))
    steps = 0
    history = []
    while True:
        error = pose_error(target, chain.fk(q))
        position_error, orientation_error = float(np.linalg.norm(error[:3])), float(np.linalg.norm(error[3:]))
        if position_error <= position_tolerance and (position_only or orientation_error <= orientation_tolerance):
            return IterativeIkResult(q, True, steps, position_error, orientation_error)
        history.append(position_error + (0.0 if position_only else 0.1 * orientation_error))  # [m], 0.1 m/rad
        stalled = len(history) > stall_steps and history[-1] > 0.99 * history[-1 - stall_steps]
        if steps == max_steps or stalled:
            return IterativeIkResult(q, False, steps, position_error, orientation_error)
        twist = error[:3] if position_only else error
        lowest, highest = np.clip(chain.lower - q, -step_limits, 0.0), np.clip(chain.upper - q, 0.0, step_limits)
        step = solve_velocity_ik(chain.jacobian(q), q, twist, chain.lower, chain.upper, lowest, highest, step_limits,
                                 settings)
        q = np.clip(q + step.joint_velocity, chain.lower, chain.upper)
        steps += 1
