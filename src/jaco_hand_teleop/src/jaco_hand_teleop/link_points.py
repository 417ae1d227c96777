"""Positions and translational Jacobians of chosen links' origins along a :class:`KinematicChain` (PyKDL)."""
from typing import List, Sequence, Tuple

import numpy as np
import PyKDL

from jaco_hand_teleop.errors import ModelError


class LinkPoints:
    """The origins of ``links`` (each the chain's tip or a link on its path): per joint vector ``q`` [rad | m],
    their positions [m] and 3 x dof Jacobians [m/s per joint rate] in the chain's base frame."""

    def __init__(self, chain, links: Sequence[str]):
        self._chain = chain   # KDL's solvers refer to its chain without owning it: keep it alive
        kdl = chain.kdl_chain
        names = [kdl.getSegment(i).getName() for i in range(kdl.getNrOfSegments())]
        self.links: Tuple[str, ...] = tuple(links)
        self.segments: List[int] = []
        for link in self.links:
            if link not in names:
                raise ModelError(f"link {link!r} is not on the chain {chain.base_link} -> {chain.tip_link}; its "
                                 "links are: " + ", ".join(names))
            self.segments.append(names.index(link) + 1)   # KDL counts the segments up to and including it
        self.dof = chain.dof
        self._fk = PyKDL.ChainFkSolverPos_recursive(kdl)
        self._jac_solver = PyKDL.ChainJntToJacSolver(kdl)
        self._q = PyKDL.JntArray(self.dof)
        self._frame = PyKDL.Frame()
        self._jac = PyKDL.Jacobian(self.dof)
        self._jac_indices = [(r, c) for r in range(3) for c in range(self.dof)]

    def _load(self, q) -> None:
        values = np.asarray(q, float).ravel()
        if values.shape != (self.dof,):
            raise ValueError(f"expected {self.dof} joint values, got {values.size}")
        for i, v in enumerate(values.tolist()):
            self._q[i] = v

    def _position(self, segment: int) -> np.ndarray:
        self._fk.JntToCart(self._q, self._frame, segment)
        p = self._frame.p
        return np.array([p[0], p[1], p[2]])

    def positions(self, q) -> List[np.ndarray]:
        """[position (3,) [m] per link] at joint values ``q``."""
        self._load(q)
        return [self._position(segment) for segment in self.segments]

    def __call__(self, q) -> List[Tuple[np.ndarray, np.ndarray]]:
        """[(position (3,) [m], Jacobian (3, dof)) per link] at joint values ``q``."""
        self._load(q)
        out = []
        for segment in self.segments:
            self._jac_solver.JntToJac(self._q, self._jac, segment)
            jac = self._jac
            out.append((self._position(segment),
                        np.array([jac[index] for index in self._jac_indices]).reshape(3, self.dof)))
        return out
