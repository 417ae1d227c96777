#!/usr/bin/env python3
"""Accuracy and speed of jaco_hand_teleop.kinematic_chain on the Jaco2 model.

Accuracy: FK against a plain numpy implementation of Kinova's DH table, the Jacobian against central finite
differences of FK. Speed: median and p99 of one FK and one Jacobian call, beside the numpy DH FK as a baseline
measured in the same run."""
import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "unit"))
from kinematics_reference import MODELS, dh_fk, fd_jacobian, rotation_angle  # noqa: E402  (independent)

from jaco_description.model_paths import BASE_LINK, TIP_LINK, urdf_path  # noqa: E402
from jaco_hand_teleop.kinematic_chain import KinematicChain  # noqa: E402


def timed(fn, inputs):
    times = []
    for x in inputs:
        t0 = time.perf_counter()
        fn(x)
        times.append(time.perf_counter() - t0)
    t = np.array(times) * 1e6
    return np.median(t), np.percentile(t, 99)


def main():
    rng = np.random.default_rng(0)
    n = 2000
    for variant in ("j2n6s300", "jaco_v1"):
        chain = KinematicChain.from_urdf_file(urdf_path(variant), BASE_LINK, TIP_LINK)
        rows, theta = MODELS[variant]
        qs = rng.uniform(0, 2 * math.pi, (n, 6))
        qs[:, 1:3] = rng.uniform(chain.lower[1:3] + 0.01, chain.upper[1:3] - 0.01, (n, 2))
        p_err, r_err, j_err = [], [], []
        for q in qs[:500]:
            ref, got = dh_fk(rows, theta(q)), chain.fk(q)
            p_err.append(np.linalg.norm(ref[:3, 3] - got[:3, 3]))
            r_err.append(rotation_angle(got[:3, :3].T @ ref[:3, :3]))
            j_err.append(float(np.abs(chain.jacobian(q) - fd_jacobian(chain, q)).max()))
        print(f"{variant}: FK vs Kinova DH over 500 random q: max position error {max(p_err):.2e} m, "
              f"max rotation error {max(r_err):.2e} rad; Jacobian vs finite differences: max {max(j_err):.2e}")
        fk_med, fk_p99 = timed(chain.fk, qs)
        jac_med, jac_p99 = timed(chain.jacobian, qs)
        base_med, base_p99 = timed(lambda q: dh_fk(rows, theta(q)), qs)
        print(f"{variant}: FK (PyKDL) median {fk_med:.1f} us, p99 {fk_p99:.1f} us | Jacobian median {jac_med:.1f} us, "
              f"p99 {jac_p99:.1f} us | baseline numpy DH FK median {base_med:.1f} us, p99 {base_p99:.1f} us")


if __name__ == "__main__":
    main()
