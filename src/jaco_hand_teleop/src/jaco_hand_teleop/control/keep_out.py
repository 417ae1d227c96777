"""Cartesian keep-out zones -- a table plane, a cylinder round the robot's base, a workspace box -- and the limit
that keeps chosen points of the arm (link origins: the tool, the wrist) out of them on every executed joint
velocity command. Pure; the regulator and the hardware safety layer both use it, each with its own braking.

Each zone boundary near a point gives a signed distance d [m] (> 0 outside the zone) with unit gradient n; the
point's approach speed -n·J_p·qdot [m/s] is bounded by the speed from which it can still stop ``stop_distance``
before the boundary at ``deceleration`` (the command held one period, then braked: the joints' own
:func:`~jaco_hand_teleop.control.motion_limits.stopping_bounds` law, in metres). A too fast command loses only
its component towards the boundary (least-squares projection in joint space, within the joint bounds), so motion
along or away from a boundary stays free; a point already inside a zone may only move out."""
from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple

import numpy as np

from jaco_hand_teleop.control.keep_out_config import KeepOutConfig
from jaco_hand_teleop.control.motion_limits import stopping_bounds
from jaco_hand_teleop.errors import ConfigError, ModelError
from jaco_hand_teleop.link_points import LinkPoints

PROJECTION_SWEEPS = 30   # cyclic projections onto the violated boundaries; what is left is scaled away
MAX_BEND_RATE = 0.5      # [m/s] the curvature's share of a bound at most (a larger one is not a curve)
CURVATURE_ROUNDS = 2     # the path's curvature re-evaluated at the limited command this often
TOLERANCE = 1e-9         # [m/s] approach speed beyond the bound that counts as kept
EZ = np.array([0.0, 0.0, 1.0])
AXES = np.eye(3)


@dataclass(frozen=True)
class KeepOutZones:
    """The zones' geometry in the base frame [m]: points stay at z >= ``floor``, outside the cylinder of
    ``base_radius`` round the z axis up to ``base_height``, and inside the box ``box_min`` .. ``box_max``."""

    floor: float
    base_radius: float
    base_height: float
    box_min: np.ndarray
    box_max: np.ndarray

    @staticmethod
    def from_config(cfg: KeepOutConfig) -> "KeepOutZones":
        return KeepOutZones(cfg.table_top + cfg.table_margin, cfg.base_radius, cfg.base_height,
                            np.array(cfg.box_min, float), np.array(cfg.box_max, float))

    def boundaries(self, p: np.ndarray) -> List[Tuple[str, float, np.ndarray]]:
        """(zone, signed distance [m] of ``p`` from it (> 0 = outside the zone), unit gradient of that distance)
        for the table plane, the base cylinder and, per axis, the nearer face of the box."""
        out = [("table", float(p[2] - self.floor), EZ)]
        rho = float(np.hypot(p[0], p[1]))
        radial = np.array([p[0] / rho, p[1] / rho, 0.0]) if rho > 1e-12 else np.array([1.0, 0.0, 0.0])
        d_side, d_top = rho - self.base_radius, float(p[2] - self.base_height)
        if d_side > 0.0 and d_top > 0.0:   # beside and above: the distance to the top edge
            distance = float(np.hypot(d_side, d_top))
            out.append(("base", distance, (d_side * radial + d_top * EZ) / distance))
        elif d_side >= d_top:
            out.append(("base", d_side, radial))
        else:
            out.append(("base", d_top, EZ))
        for axis in range(3):
            low, high = float(p[axis] - self.box_min[axis]), float(self.box_max[axis] - p[axis])
            unit = AXES[axis]
            out.append(("box", low, unit) if low < high else ("box", high, -unit))
        return out

    def inside(self, p: np.ndarray) -> str:
        """The zone ``p`` [m] is in ("" = none)."""
        for zone, distance, _ in self.boundaries(p):
            if distance < 0.0:
                return zone
        return ""


class KeepOut:
    """The zones, the points that must stay out of them, and the braking of one layer."""

    def __init__(self, zones: KeepOutZones, points: LinkPoints, deceleration: float, stop_distance: float):
        self.zones, self.points = zones, points
        self.deceleration, self.stop_distance = float(deceleration), float(stop_distance)

    @staticmethod
    def from_config(cfg: KeepOutConfig, chain, section: str = "keep_out") -> Optional["KeepOut"]:
        """None when disabled. Raises ConfigError when the chain's base is not ``base_link`` or a point is not on
        the chain."""
        if not cfg.enabled:
            return None
        if chain.base_link != cfg.base_link:
            raise ConfigError(f"{section}.base_link: the zones are given in {cfg.base_link!r} but the arm's chain "
                              f"starts at {chain.base_link!r}")
        try:
            points = LinkPoints(chain, cfg.points)
        except ModelError as exc:
            raise ConfigError(f"{section}.points: {exc}") from None
        return KeepOut(KeepOutZones.from_config(cfg), points, cfg.deceleration, cfg.stop_distance)

    def violations(self, q: Sequence[float]) -> List[Tuple[str, str]]:
        """[(zone, link)] of the points inside a zone at joint values ``q`` [rad | m]."""
        found = []
        for link, (p, _) in zip(self.points.links, self.points(q)):
            zone = self.zones.inside(p)
            if zone:
                found.append((zone, link))
        return found

    def limit(self, q: Sequence[float], qdot: np.ndarray, period: float, lowest: np.ndarray,
              highest: np.ndarray) -> Tuple[np.ndarray, str]:
        """(``qdot`` [rad/s] reduced so that no point approaches a zone faster than it can stop before it, within
        [``lowest``, ``highest``] (each bound containing 0), what limited it as "<zone> (<link>)" or "").
        ``period`` [s]: how long the command is held."""
        wanted, q = np.asarray(qdot, float), np.asarray(q, float)
        here = self.points(q)
        rows, distances, normals, names = [], [], [], []
        for k, (link, (p, jac)) in enumerate(zip(self.points.links, here)):
            for zone, distance, normal in self.zones.boundaries(p):
                rows.append(normal @ jac)
                distances.append(distance)
                normals.append((k, normal))
                names.append(f"{zone} ({link})")
        c = np.array(rows)
        room = np.array(distances) - self.stop_distance
        braking = -stopping_bounds(np.zeros(room.size), np.full(room.size, -np.inf), room, 0.0, self.deceleration,
                                   period)[1]   # [m/s] the lowest rate of change of each distance
        # only boundaries some command within the bounds could approach too fast
        near = np.minimum(c * lowest, c * highest).sum(axis=1) < braking + MAX_BEND_RATE
        if not np.any(near):
            return wanted, ""
        c, braking = c[near], braking[near]
        normals = [n for n, keep in zip(normals, near) if keep]
        names = [n for n, keep in zip(names, near) if keep]
        x, reason = wanted, ""
        for _ in range(CURVATURE_ROUNDS):
            # where the points really are after the period at this command: the path's curvature (second order
            # in qdot) is taken off each bound, so a point sliding along a boundary does not creep into the zone
            ahead = self.points.positions(q + x * period)
            bent = [p_next - p - jac @ x * period for (p, jac), p_next in zip(here, ahead)]
            bend_rate = np.array([normal @ bent[k] for k, normal in normals]) / period
            bound = braking - np.minimum(np.maximum(bend_rate, -MAX_BEND_RATE), MAX_BEND_RATE)
            residual = c @ wanted - bound
            if np.all(residual >= -TOLERANCE):
                return wanted, reason
            reason = reason or names[int(np.argmin(residual))]
            x = _project(c, bound, wanted, lowest, highest)
        return x, reason


def _project(c: np.ndarray, bound: np.ndarray, x: np.ndarray, lowest: np.ndarray, highest: np.ndarray):
    """``x`` moved into {c·x >= bound} within [lowest, highest] (cyclic projections, then scaled towards 0 for what
    is left, with the bounds taken at most 0: at rest the path does not curve, so 0 keeps every bound)."""
    norms = np.einsum("ij,ij->i", c, c)
    for _ in range(PROJECTION_SWEEPS):
        for i in range(len(bound)):
            r = c[i] @ x - bound[i]
            if r < 0.0 and norms[i] > 0.0:
                x = x - (r / norms[i]) * c[i]
        x = np.minimum(np.maximum(x, lowest), highest)
        if np.all(c @ x - bound >= -TOLERANCE):
            return x
    rate, bound = c @ x, np.minimum(bound, 0.0)
    short = rate - bound < -TOLERANCE   # there rate < bound <= 0: scaling towards 0 keeps every bound
    if np.any(short):
        x = x * float(np.min(bound[short] / rate[short]))
    return x
