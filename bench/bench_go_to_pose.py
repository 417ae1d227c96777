#!/usr/bin/env python3
"""Go-to-pose IK on arms nobody here wrote, side by side in one run: ours (jaco_hand_teleop.control.global_ik,
restarts under a time budget), PyKDL's ChainIkSolverPos_NR_JL (one attempt from the start) and TRAC-IK (PyPI
pytracik, if installed; 'Speed' mode, the same time budget, the chain's limits set explicitly because it reads a
<safety_controller> as [0, 0]). Targets: FK of random in-limit joint vectors, each solved from another random
in-limit start. Success: our FK of the answer within 1 mm and 0.01 rad (position only under 6 DOF) and inside the
joint limits. Usage: bench_go_to_pose.py [N=200 per arm] [ARM ...] (arms: tests/unit/control_arms.ARM_MODELS)."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "unit"))
from bench_ik import kdl_nr_jl, score  # noqa: E402
from control_arms import ARM_MODELS  # noqa: E402
from jaco_hand_teleop.kinematic_chain import KinematicChain  # noqa: E402
from jaco_hand_teleop.control.global_ik import GlobalIkSettings, solve_global_ik  # noqa: E402
from jaco_hand_teleop.control.iterative_ik import random_configuration  # noqa: E402

SETTINGS = GlobalIkSettings()
FINITE_CONTINUOUS = 2.0 * np.pi   # [rad] range given to TRAC-IK for continuous joints


def ours(chain):
    rng = np.random.default_rng(7)
    return lambda target, start: solve_global_ik(chain, target, start, SETTINGS, rng).q


def trac_ik(chain, urdf_text):
    try:
        import pytracik
    except ImportError:
        return None
    solver = pytracik.TRAC_IK(chain.base_link, chain.tip_link, urdf_text, SETTINGS.time_budget, 1e-5,
                              pytracik.SolveType.Speed)
    lower = np.where(np.isfinite(chain.lower), chain.lower, -FINITE_CONTINUOUS)
    upper = np.where(np.isfinite(chain.upper), chain.upper, FINITE_CONTINUOUS)
    pytracik.set_joint_limits(solver, lower.tolist(), upper.tolist())

    def solve(target, start):
        w, x, y, z = _quaternion(target[:3, :3])
        out = pytracik.ik(solver, np.asarray(start, float), *target[:3, 3], x, y, z, w)
        if out[0] < 0:
            return None
        # limits are float32 inside TRAC-IK: answers can sit 1e-7 rad outside, clip to the true limits
        return np.minimum(np.maximum(np.asarray(out[1:]), chain.lower), chain.upper)
    return solve


def _quaternion(r):
    """(w, x, y, z) of the rotation matrix ``r`` (Shepperd's method)."""
    t = np.trace(r)
    if t > 0:
        s = 2.0 * np.sqrt(1.0 + t)
        return 0.25 * s, (r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s
    i = int(np.argmax(np.diag(r)))
    j, k = (i + 1) % 3, (i + 2) % 3
    s = 2.0 * np.sqrt(1.0 + r[i, i] - r[j, j] - r[k, k])
    q = np.empty(4)
    q[0] = (r[k, j] - r[j, k]) / s
    q[1 + i], q[1 + j], q[1 + k] = 0.25 * s, (r[j, i] + r[i, j]) / s, (r[k, i] + r[i, k]) / s
    return tuple(q)


def main(argv) -> int:
    n = int(argv[0]) if argv and argv[0].isdigit() else 200
    names = [a for a in argv if not a.isdigit()] or list(ARM_MODELS)
    unknown = [a for a in names if a not in ARM_MODELS]
    if unknown:
        print(f"bench_go_to_pose: unknown arm {', '.join(unknown)}; choose from {', '.join(ARM_MODELS)}",
              file=sys.stderr)
        return 2
    print(f"go-to-pose IK, {n} random reachable targets per arm from random starts; success = 1 mm / 0.01 rad "
          f"inside the limits; budget {SETTINGS.time_budget * 1e3:g} ms")
    print(f"{'arm':18s} {'solver':30s} {'success':>8s} {'median [ms]':>12s} {'p99 [ms]':>9s}")
    for name in names:
        text_of, base, tip = ARM_MODELS[name]
        urdf_text = text_of()
        chain = KinematicChain.from_urdf_string(urdf_text, base, tip)
        rng = np.random.default_rng(42)
        cases = [(chain.fk(random_configuration(chain, rng)), random_configuration(chain, rng)) for _ in range(n)]
        solvers = [("ours (global_ik)", ours(chain)), ("PyKDL NR_JL (one attempt)", kdl_nr_jl(chain))]
        tracik = trac_ik(chain, urdf_text)
        if tracik is not None:
            solvers.append(("TRAC-IK (pytracik, Speed)", tracik))
        for label, solve in solvers:
            ok, times = score(chain, solve, cases)
            t = times * 1e3
            print(f"{name:18s} {label:30s} {100.0 * ok / n:7.1f}% {np.median(t):12.2f} {np.percentile(t, 99):9.2f}",
                  flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
