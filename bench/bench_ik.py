#!/usr/bin/env python3
"""IK success rate and time on the same random reachable targets for three solvers, side by side:
the regulator's velocity IK as an iterative solver (jaco_hand_teleop.control.iterative_ik, default regulator
settings), PyKDL's ChainIkSolverPos_NR_JL, and pybullet's
calculateInverseKinematics. Targets: FK of random in-limit joint vectors; each solver starts from the same other
random in-limit vector (pybullet: see pybullet_ik). Success: our FK of the answer within 1 mm and 0.01 rad of
the target, answer within the joint limits. Usage: bench_ik.py [N=1000] [variant=j2n6s300]"""
import sys
import time

import numpy as np
import PyKDL
import pybullet
from scipy.spatial.transform import Rotation

from jaco_description.model_paths import BASE_LINK, TIP_LINK, urdf_path
from jaco_hand_teleop.config_loading import load_config
from jaco_hand_teleop.control.iterative_ik import random_configuration, solve_pose_iteratively
from jaco_hand_teleop.control.pose_error import pose_error
from jaco_hand_teleop.control.regulator_config import RegulatorConfig
from jaco_hand_teleop.kinematic_chain import KinematicChain

MAX_ITERATIONS = 200
CONTINUOUS_RANGE = 2.0 * np.pi  # [rad] bounds given to solvers that need finite ones for continuous joints


def success(chain, target, q) -> bool:
    """Our FK of ``q`` within 1 mm and 0.01 rad of ``target`` (position only under 6 DOF), inside the limits."""
    if q is None or not np.all(np.isfinite(q)) or not chain.within_limits(q):
        return False
    e = pose_error(target, chain.fk(q))
    return bool(np.linalg.norm(e[:3]) <= 1e-3 and (chain.dof < 6 or np.linalg.norm(e[3:]) <= 0.01))


def score(chain, solve, cases):
    """(successes, solve times [s]) of ``solve(target, start)`` over the (target, start) ``cases``."""
    ok, times = 0, []
    for target, start in cases:
        t0 = time.perf_counter()
        q = solve(target, start)
        times.append(time.perf_counter() - t0)
        ok += success(chain, target, q)
    return ok, np.array(times)


def ours(chain, settings):
    def solve(target, start):
        return solve_pose_iteratively(chain, target, start, settings, max_steps=MAX_ITERATIONS).q
    return solve


def kdl_nr_jl(chain):
    finite = lambda v, sign: np.where(np.isfinite(v), v, sign * CONTINUOUS_RANGE)
    q_min, q_max = PyKDL.JntArray(chain.dof), PyKDL.JntArray(chain.dof)
    for i, (lo, hi) in enumerate(zip(finite(chain.lower, -1), finite(chain.upper, 1))):
        q_min[i], q_max[i] = lo, hi
    fk = PyKDL.ChainFkSolverPos_recursive(chain.kdl_chain)
    vel = PyKDL.ChainIkSolverVel_pinv(chain.kdl_chain)
    solver = PyKDL.ChainIkSolverPos_NR_JL(chain.kdl_chain, q_min, q_max, fk, vel, MAX_ITERATIONS, 1e-6)
    q_in, q_out = PyKDL.JntArray(chain.dof), PyKDL.JntArray(chain.dof)
    keep_alive = (q_min, q_max, fk, vel)  # KDL's solver holds references to these

    def solve(target, start, _held=keep_alive):
        for i, v in enumerate(start):
            q_in[i] = v
        frame = PyKDL.Frame(PyKDL.Rotation(*target[:3, :3].ravel()), PyKDL.Vector(*target[:3, 3]))
        solver.CartToJnt(q_in, frame, q_out)
        return np.array([q_out[i] for i in range(chain.dof)])
    return solve


def pybullet_ik(chain, path, with_limits: bool, calls: int):
    """pybullet's IK: one call with the joint limits (its null-space variant), or, without limits (its plain
    damped least squares), re-called from its own previous answer up to ``calls`` times until it succeeds."""
    client = pybullet.connect(pybullet.DIRECT)
    body = pybullet.loadURDF(path, useFixedBase=True, physicsClientId=client)
    joints = [pybullet.getJointInfo(body, j, physicsClientId=client)
              for j in range(pybullet.getNumJoints(body, physicsClientId=client))]
    movable = [info[1].decode() for info in joints if info[2] != pybullet.JOINT_FIXED]
    index = {info[1].decode(): info[0] for info in joints}
    tip = next(info[0] for info in joints if info[12].decode() == chain.tip_link)
    arm = [movable.index(name) for name in chain.joint_names]
    lower = np.full(len(movable), -CONTINUOUS_RANGE)
    upper = np.full(len(movable), CONTINUOUS_RANGE)
    lower[arm] = np.where(np.isfinite(chain.lower), chain.lower, -CONTINUOUS_RANGE)
    upper[arm] = np.where(np.isfinite(chain.upper), chain.upper, CONTINUOUS_RANGE)
    world_from_base = _world_pose_of_base(chain, body, client)

    def solve(target, start):
        world = world_from_base @ target
        position, quat = world[:3, 3].tolist(), Rotation.from_matrix(world[:3, :3]).as_quat().tolist()
        limits = {}
        if with_limits:
            rest = np.zeros(len(movable))
            rest[arm] = start
            limits = dict(lowerLimits=lower.tolist(), upperLimits=upper.tolist(),
                          jointRanges=(upper - lower).tolist(), restPoses=rest.tolist())
        q = np.array(start, float)
        for _ in range(calls):
            for name, value in zip(chain.joint_names, q):
                pybullet.resetJointState(body, index[name], value, physicsClientId=client)
            q = np.array(pybullet.calculateInverseKinematics(
                body, tip, position, quat, maxNumIterations=MAX_ITERATIONS, residualThreshold=1e-6,
                physicsClientId=client, **limits))[arm]
            if success(chain, target, q):
                break
        return q
    return solve


def _world_pose_of_base(chain, body, client) -> np.ndarray:
    """The chain's base link in pybullet's world (the loaded URDF's root), from pybullet's own link states."""
    for j in range(pybullet.getNumJoints(body, physicsClientId=client)):
        if pybullet.getJointInfo(body, j, physicsClientId=client)[12].decode() == chain.base_link:
            pos, quat = pybullet.getLinkState(body, j, physicsClientId=client)[4:6]
            pose = np.eye(4)
            pose[:3, :3] = np.array(pybullet.getMatrixFromQuaternion(quat)).reshape(3, 3)
            pose[:3, 3] = pos
            return pose
    return np.eye(4)  # the base link is the URDF's root


def main(argv) -> int:
    n = int(argv[0]) if argv else 1000
    variant = argv[1] if len(argv) > 1 else "j2n6s300"
    path = urdf_path(variant)
    chain = KinematicChain.from_urdf_file(path, BASE_LINK, TIP_LINK)
    rng = np.random.default_rng(42)
    cases = [(chain.fk(random_configuration(chain, rng)), random_configuration(chain, rng)) for _ in range(n)]
    settings = load_config(RegulatorConfig, {}).ik_settings()
    solvers = [("ours (regulator settings)", ours(chain, settings)),
               ("PyKDL ChainIkSolverPos_NR_JL", kdl_nr_jl(chain)),
               ("pybullet IK, limits, 1 call", pybullet_ik(chain, path, with_limits=True, calls=1)),
               ("pybullet IK, no limits, <= 20 calls", pybullet_ik(chain, path, with_limits=False, calls=20))]
    print(f"IK on {n} random reachable targets of {variant} ({chain.dof} DOF), max {MAX_ITERATIONS} iterations, "
          f"success = within 1 mm and 0.01 rad, inside the joint limits")
    print(f"{'solver':38s} {'success':>9s} {'median [us]':>12s} {'p99 [us]':>10s}")
    for name, solve in solvers:
        ok, times = score(chain, solve, cases)
        t = times * 1e6
        print(f"{name:38s} {100.0 * ok / n:8.1f}% {np.median(t):12.0f} {np.percentile(t, 99):10.0f}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
