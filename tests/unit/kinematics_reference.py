"""Independent references for the kinematics tests and bench: Kinova's DH tables written out from Kinova's
published parameters (not from jaco_description's generator) and the central finite-difference Jacobian."""
import math

import numpy as np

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
    """4x4 tool pose of a standard DH chain."""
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
    """Angle [rad] of the rotation matrix ``r``."""
    return math.acos(max(-1.0, min(1.0, (np.trace(r) - 1) / 2)))


def fd_jacobian(chain, q, h=1e-6):
    """6 x dof Jacobian (v; w) of ``chain.fk`` by central differences with step ``h`` [rad | m]."""
    q = np.asarray(q, float)
    rotation = chain.fk(q)[:3, :3]
    cols = []
    for j in range(chain.dof):
        dq = np.zeros(chain.dof)
        dq[j] = h
        plus, minus = chain.fk(q + dq), chain.fk(q - dq)
        skew = (plus[:3, :3] - minus[:3, :3]) / (2 * h) @ rotation.T   # skew(w)
        cols.append(np.concatenate([(plus[:3, 3] - minus[:3, 3]) / (2 * h), [skew[2, 1], skew[0, 2], skew[1, 0]]]))
    return np.column_stack(cols)
