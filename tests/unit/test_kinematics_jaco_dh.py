"""FK and Jacobian of the committed Jaco URDFs against an independent implementation of Kinova's DH tables.

The reference below is written from Kinova's published DH parameters (see docs/ and mission.md's errata), not
from jaco_description's generator, so a mistake in either shows up here."""
import math

import numpy as np
import pytest

from jaco_description.model_paths import BASE_LINK, TIP_LINK, urdf_path
from jaco_hand_teleop.kinematic_chain import KinematicChain

PI = math.pi


def kinova_dh(D4, D5, D6, theta6_offset, aa=PI / 6, D1=0.2755, D2=0.4100, D3=0.2073, e2=0.0098):
    """(alpha, a, d) rows and the q -> theta map of Kinova's 6-DOF curved-wrist DH model."""
    sa, s2a = math.sin(aa), math.sin(2 * aa)
    d4b = D3 + sa / s2a * D4
    d5b = sa / s2a * D4 + sa / s2a * D5
    d6b = sa / s2a * D5 + D6
    rows = [(PI / 2, 0, D1), (PI, D2, 0), (PI / 2, 0, -e2), (2 * aa, 0, -d4b), (2 * aa, 0, -d5b), (PI, 0, -d6b)]

    def theta(q):
        return [-q[0], q[1] - PI / 2, q[2] + PI / 2, q[3], q[4] - PI, q[5] + theta6_offset]
    return rows, theta


def dh_fk(rows, thetas):
    t = np.eye(4)
    for (alpha, a, d), th in zip(rows, thetas):
        ct, st, ca, sa = math.cos(th), math.sin(th), math.cos(alpha), math.sin(alpha)
        t = t @ np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st], [0, sa, ca, d],
                          [0, 0, 0, 1]])
    return t


MODELS = {
    "j2n6s300": kinova_dh(D4=0.0741, D5=0.0741, D6=0.1600, theta6_offset=PI / 2),
    "jaco_v1": kinova_dh(D4=0.0743, D5=0.0743, D6=0.1687, theta6_offset=5 * PI / 9),
}


def rotation_angle(r):
    return math.acos(max(-1.0, min(1.0, (np.trace(r) - 1) / 2)))


@pytest.mark.parametrize("variant", sorted(MODELS))
def test_fk_matches_kinova_dh(variant):
    chain = KinematicChain.from_urdf_file(urdf_path(variant), BASE_LINK, TIP_LINK)
    rows, theta = MODELS[variant]
    rng = np.random.default_rng(1)
    worst_p = worst_r = 0.0
    for _ in range(200):
        q = rng.uniform(0, 2 * PI, 6)
        q[1:3] = rng.uniform(chain.lower[1:3], chain.upper[1:3])
        ref = dh_fk(rows, theta(q))
        got = chain.fk(q)
        worst_p = max(worst_p, np.linalg.norm(got[:3, 3] - ref[:3, 3]))
        worst_r = max(worst_r, rotation_angle(got[:3, :3].T @ ref[:3, :3]))
    assert worst_p <= 1e-6 and worst_r <= 1e-6, (worst_p, worst_r)


def test_variants_differ_by_centimetres():
    """The v1 and Jaco2 models must not be the same file by accident: at home their tools are cm apart."""
    home = np.array([4.8047, 2.9248, 1.0020, 4.2032, 1.4458, 1.3233])
    jaco2 = KinematicChain.from_urdf_file(urdf_path("j2n6s300"), BASE_LINK, TIP_LINK).fk(home)
    v1 = KinematicChain.from_urdf_file(urdf_path("jaco_v1"), BASE_LINK, TIP_LINK).fk(home)
    assert 0.005 < np.linalg.norm(jaco2[:3, 3] - v1[:3, 3]) < 0.05


def test_home_pose_is_in_front_of_and_above_the_base():
    """Kinova's home puts the tool about 0.2 m in front of the base (-y in Kinova's base frame) and 0.5 m up."""
    home = np.array([4.8047, 2.9248, 1.0020, 4.2032, 1.4458, 1.3233])
    chain = KinematicChain.from_urdf_file(urdf_path("j2n6s300"), BASE_LINK, TIP_LINK)
    p = chain.fk(home)[:3, 3]
    assert 0.3 < p[2] < 0.7
    assert 0.15 < math.hypot(p[0], p[1]) < 0.7


@pytest.mark.parametrize("variant", ["j2n6s300", "jaco_v1", "thesis"])
def test_jacobian_matches_finite_differences(variant):
    chain = KinematicChain.from_urdf_file(urdf_path(variant), BASE_LINK, TIP_LINK)
    rng = np.random.default_rng(2)
    h = 1e-6
    worst = 0.0
    for _ in range(50):
        q = rng.uniform(0, 2 * PI, 6)
        q[1:3] = rng.uniform(chain.lower[1:3] + 0.01, chain.upper[1:3] - 0.01)
        jac = chain.jacobian(q)
        for j in range(6):
            dq = np.zeros(6)
            dq[j] = h
            plus, minus = chain.fk(q + dq), chain.fk(q - dq)
            v = (plus[:3, 3] - minus[:3, 3]) / (2 * h)
            dr = (plus[:3, :3] - minus[:3, :3]) / (2 * h) @ chain.fk(q)[:3, :3].T   # skew(w)
            w = np.array([dr[2, 1], dr[0, 2], dr[1, 0]])
            worst = max(worst, np.abs(jac[:3, j] - v).max(), np.abs(jac[3:, j] - w).max())
    assert worst <= 1e-6, worst


def test_jaco_limits_are_kinova_s():
    chain = KinematicChain.from_urdf_file(urdf_path("j2n6s300"), BASE_LINK, TIP_LINK)
    assert chain.joint_names == tuple(f"j2n6s300_joint_{k}" for k in range(1, 7))
    assert list(chain.continuous) == [True, False, False, True, True, True]
    np.testing.assert_allclose(chain.lower[1:3], [0.8203, 0.3316])
    np.testing.assert_allclose(chain.upper[1:3], [5.4629, 5.9516])
    np.testing.assert_allclose(chain.velocity_limits, [0.628] * 3 + [0.838] * 3)
