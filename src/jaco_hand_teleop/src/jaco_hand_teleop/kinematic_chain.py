"""Forward kinematics and the geometric Jacobian of a serial chain taken from any URDF, through PyKDL."""
from typing import Tuple

import numpy as np
import PyKDL

from jaco_hand_teleop.errors import ModelError
from jaco_hand_teleop.urdf_model import UrdfJoint, UrdfModel, load_urdf_file, parse_urdf

MIN_DOF = 3


def _kdl_frame(transform: np.ndarray) -> PyKDL.Frame:
    rotation = PyKDL.Rotation(*(float(v) for v in transform[:3, :3].ravel()))
    return PyKDL.Frame(rotation, PyKDL.Vector(*(float(v) for v in transform[:3, 3])))


def _kdl_joint(joint: UrdfJoint) -> PyKDL.Joint:
    """A KDL joint located at the joint frame's origin, its axis expressed in the parent link frame."""
    if not joint.movable:
        return PyKDL.Joint(joint.name, PyKDL.Joint.Fixed)
    origin = PyKDL.Vector(*(float(v) for v in joint.origin[:3, 3]))
    axis = PyKDL.Vector(*(float(v) for v in joint.origin[:3, :3] @ joint.axis))
    kind = PyKDL.Joint.TransAxis if joint.type == "prismatic" else PyKDL.Joint.RotAxis
    return PyKDL.Joint(joint.name, origin, axis, kind)


class KinematicChain:
    """The serial chain of movable joints from ``base_link`` to ``tip_link`` of a URDF.

    Joint values are in URDF units [rad | m], ordered base to tip (``joint_names``). Poses and the Jacobian are
    expressed in the base link's frame; the Jacobian's reference point is the tip frame's origin and its rows are
    (vx, vy, vz, wx, wy, wz)."""

    def __init__(self, model: UrdfModel, base_link: str, tip_link: str):
        path = model.path(base_link, tip_link)
        for joint in path:
            if joint.type in ("floating", "planar"):
                raise ModelError(f"joint {joint.name!r} between {base_link!r} and {tip_link!r} is {joint.type}: "
                                 "only revolute, continuous, prismatic and fixed joints can form a chain")
        movable = [j for j in path if j.movable]
        if len(movable) < MIN_DOF:
            raise ModelError(f"the chain {base_link!r} -> {tip_link!r} has {len(movable)} movable joint(s)"
                             + (f" ({', '.join(j.name for j in movable)})" if movable else "")
                             + f"; at least {MIN_DOF} are needed")
        self.base_link, self.tip_link = base_link, tip_link
        self.joints: Tuple[UrdfJoint, ...] = tuple(movable)
        self.joint_names: Tuple[str, ...] = tuple(j.name for j in movable)
        self.dof = len(movable)
        self.lower = np.array([j.lower for j in movable])
        self.upper = np.array([j.upper for j in movable])
        self.velocity_limits = np.array([j.velocity for j in movable])
        self.effort_limits = np.array([j.effort for j in movable])
        self.continuous = np.array([j.type == "continuous" for j in movable])
        self.prismatic = np.array([j.type == "prismatic" for j in movable])
        self._chain = PyKDL.Chain()
        for joint in path:
            self._chain.addSegment(PyKDL.Segment(joint.child, _kdl_joint(joint), _kdl_frame(joint.origin)))
        self._fk_solver = PyKDL.ChainFkSolverPos_recursive(self._chain)
        self._jac_solver = PyKDL.ChainJntToJacSolver(self._chain)
        self._q = PyKDL.JntArray(self.dof)
        self._frame = PyKDL.Frame()
        self._jac = PyKDL.Jacobian(self.dof)
        self._jac_indices = [(r, c) for r in range(6) for c in range(self.dof)]

    @classmethod
    def from_urdf_string(cls, xml_text: str, base_link: str, tip_link: str) -> "KinematicChain":
        return cls(parse_urdf(xml_text), base_link, tip_link)

    @classmethod
    def from_urdf_file(cls, path: str, base_link: str, tip_link: str) -> "KinematicChain":
        return cls(load_urdf_file(path), base_link, tip_link)

    @property
    def kdl_chain(self) -> PyKDL.Chain:
        """The underlying PyKDL chain (for KDL's own solvers)."""
        return self._chain

    def _load(self, q) -> None:
        q = np.asarray(q, dtype=float).ravel()
        if q.shape != (self.dof,):
            raise ValueError(f"expected {self.dof} joint values ({', '.join(self.joint_names)}), got {q.shape[0]}")
        joints = self._q
        for i, value in enumerate(q.tolist()):
            joints[i] = value

    def _pose(self) -> np.ndarray:
        """The tip pose of the loaded joint values as a 4x4 numpy array (read straight out of KDL's frame)."""
        self._fk_solver.JntToCart(self._q, self._frame)
        m, p = self._frame.M, self._frame.p
        return np.array([[m[0, 0], m[0, 1], m[0, 2], p[0]], [m[1, 0], m[1, 1], m[1, 2], p[1]],
                         [m[2, 0], m[2, 1], m[2, 2], p[2]], [0.0, 0.0, 0.0, 1.0]])

    def _jacobian(self) -> np.ndarray:
        """The Jacobian of the loaded joint values as a 6 x dof numpy array."""
        self._jac_solver.JntToJac(self._q, self._jac)
        jac = self._jac
        return np.array([jac[index] for index in self._jac_indices]).reshape(6, self.dof)

    def fk(self, q) -> np.ndarray:
        """4x4 pose of the tip frame in the base frame at joint values ``q`` [rad | m]."""
        self._load(q)
        return self._pose()

    def jacobian(self, q) -> np.ndarray:
        """6 x dof geometric Jacobian at ``q``: tip twist (v [m/s], w [rad/s]) in the base frame per joint rate."""
        self._load(q)
        return self._jacobian()

    def pose_and_jacobian(self, q) -> Tuple[np.ndarray, np.ndarray]:
        """(:meth:`fk`, :meth:`jacobian`) at ``q``, loading the joint values once."""
        self._load(q)
        return self._pose(), self._jacobian()

    def within_limits(self, q, margin: float = 0.0) -> bool:
        """True when every joint of ``q`` lies inside its limits shrunk by ``margin`` [rad | m]."""
        q = np.asarray(q, dtype=float)
        return bool(np.all(q >= self.lower + margin) and np.all(q <= self.upper - margin))
