"""FK and Jacobian of the committed Jaco URDFs against an independent implementation of Kinova's DH tables.

The reference (kinematics_reference.py) is written from Kinova's published DH parameters, not
from jaco_description's generator, so a mistake in either shows up here."""
import math

import numpy as np
import pytest

from jaco_description.model_paths import BASE_LINK, TIP_LINK, urdf_path
from jaco_hand_teleop.kinematic_chain import KinematicChain
from kinematics_reference import MODELS, dh_fk, fd_jacobian, rotation_angle

PI = math.pi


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
    worst = 0.0
    for _ in range(50):
        q = rng.uniform(0, 2 * PI, 6)
        q[1:3] = rng.uniform(chain.lower[1:3] + 0.01, chain.upper[1:3] - 0.01)
        worst = max(worst, float(np.abs(chain.jacobian(q) - fd_jacobian(chain, q)).max()))
    assert worst <= 1e-6, worst


def test_jaco_limits_are_kinova_s():
    chain = KinematicChain.from_urdf_file(urdf_path("j2n6s300"), BASE_LINK, TIP_LINK)
    assert chain.joint_names == tuple(f"j2n6s300_joint_{k}" for k in range(1, 7))
    assert list(chain.continuous) == [True, False, False, True, True, True]
    np.testing.assert_allclose(chain.lower[1:3], [0.8203, 0.3316])
    np.testing.assert_allclose(chain.upper[1:3], [5.4629, 5.9516])
    np.testing.assert_allclose(chain.velocity_limits, [0.628] * 3 + [0.838] * 3)
