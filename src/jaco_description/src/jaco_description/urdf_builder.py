"""Build the URDF of a Jaco 6-DOF 3-finger arm from its DH model, with Kinova's frame and joint names.

Frames: ``j2n6s300_link_base`` is the DH base frame 0 and ``j2n6s300_end_effector`` the DH tool frame 6, as in
Kinova's documentation; joint k turns link k by the Kinova API angle q_k [rad] (URDF angle = API angle), the DH
angle offsets and the sign of joint 1 being absorbed in the joint origins and axes. Geometry is primitive
(cylinders along the DH offsets, actuator drums on the joint axes, a hand and three fingers); masses add up to
the arm's 5.6 kg with the thesis's actuator masses (K-75+ 0.64 kg, K-58 0.39 kg).
"""
import math
from dataclasses import dataclass
from typing import List, Sequence, Tuple
from xml.sax.saxutils import quoteattr

import numpy as np

from jaco_description.dh_parameters import (EFFORT_LIMITS, JOINT_LIMITS, VELOCITY_LIMITS, DhRow, JacoGeometry)

PREFIX = "j2n6s300"
BASE_HEIGHT = 0.15675   # [m] height of joint 1's actuator above the base frame (Kinova's base housing)
FINGER_UPPER = 1.51     # [rad] finger joint range: 0 = open .. FINGER_UPPER = closed
FINGER_VELOCITY = 1.0   # [rad/s]
FINGER_EFFORT = 2.0     # [N m]: about 7 N at the finger's 0.06 m mid-length... with margin
ACTUATOR_MASS = (0.64, 0.64, 0.64, 0.39, 0.39, 0.39)   # [kg] K-75+ x3, K-58 x3 (thesis tables 3.2, 3.3)
STRUCTURE_MASS = (0.10, 0.36, 0.20, 0.10, 0.05, 0.60)  # [kg] shells, carbon tubes, hand on links 1..6
BASE_MASS = 0.90        # [kg] base housing with electronics
FINGER_MASS = 0.2 / 3   # [kg] each finger
FINGER_LENGTH = 0.09    # [m]
FINGER_SETBACK = 0.085  # [m] finger hinges lie this far behind the end-effector point, along the tool axis
FINGER_RADIUS = 0.032   # [m] distance of the finger hinges from the tool axis
FINGER_SPLAY = 0.25     # [rad] outward tilt of an open finger
FINGER_AZIMUTH = (0.0, 2 * math.pi / 3, -2 * math.pi / 3)   # [rad] hinge positions around the tool axis
LINK_RADIUS = (0.045, 0.042, 0.038, 0.032, 0.03, 0.03)       # [m] tube radius of links 1..6
PALM_RADIUS = 0.045     # [m] the hand body that carries the fingers
DRUM = ((0.05, 0.09),) * 3 + ((0.038, 0.07),) * 3            # [m] (radius, length) of actuator 1..6
CARBON = "0.15 0.15 0.17 1"
METAL = "0.65 0.66 0.70 1"


def _rz(theta: float) -> np.ndarray:
    c, s = math.cos(theta), math.sin(theta)
    t = np.eye(4)
    t[:2, :2] = [[c, -s], [s, c]]
    return t


def _rx(alpha: float) -> np.ndarray:
    c, s = math.cos(alpha), math.sin(alpha)
    t = np.eye(4)
    t[1:3, 1:3] = [[c, -s], [s, c]]
    return t


def _ry(beta: float) -> np.ndarray:
    c, s = math.cos(beta), math.sin(beta)
    t = np.eye(4)
    t[0, 0], t[0, 2], t[2, 0], t[2, 2] = c, s, -s, c
    return t


def _trans(x: float, y: float, z: float) -> np.ndarray:
    t = np.eye(4)
    t[:3, 3] = (x, y, z)
    return t


def _fixed_part(row: DhRow) -> np.ndarray:
    """Tz(d) Tx(a) Rx(alpha) of a DH row."""
    return _trans(0, 0, row.d) @ _trans(row.a, 0, 0) @ _rx(row.alpha)


def _rpy(rotation: np.ndarray) -> Tuple[float, float, float]:
    """URDF roll, pitch, yaw of a rotation matrix (R = Rz(yaw) Ry(pitch) Rx(roll))."""
    pitch = math.atan2(-rotation[2, 0], math.hypot(rotation[0, 0], rotation[1, 0]))
    if abs(math.cos(pitch)) < 1e-9:  # gimbal lock: put everything in yaw
        return 0.0, pitch, math.atan2(-rotation[0, 1], rotation[1, 1])
    return (math.atan2(rotation[2, 1], rotation[2, 2]), pitch, math.atan2(rotation[1, 0], rotation[0, 0]))


def _num(value: float) -> str:
    text = f"{value:.12g}"
    return "0" if text in ("-0", "0") else text


def _origin(transform: np.ndarray) -> str:
    xyz = " ".join(_num(v) for v in transform[:3, 3])
    rpy = " ".join(_num(v) for v in _rpy(transform[:3, :3]))
    return f'<origin xyz="{xyz}" rpy="{rpy}"/>'


@dataclass(frozen=True)
class _Solid:
    """A primitive in a link frame: a cylinder (radius, length) along z or a box (sx, sy, sz), posed by ``pose``."""

    kind: str                # "cylinder" | "box"
    size: Tuple[float, ...]  # cylinder: (radius, length); box: (sx, sy, sz) [m]
    pose: np.ndarray         # 4x4 in the link frame
    rgba: str

    def volume(self) -> float:
        if self.kind == "cylinder":
            return math.pi * self.size[0] ** 2 * self.size[1]
        return float(np.prod(self.size))

    def inertia_about_centre(self, mass: float) -> np.ndarray:
        """3x3 inertia [kg m^2] of the solid in its own axes."""
        if self.kind == "cylinder":
            r, h = self.size
            i_xx = mass * (3 * r * r + h * h) / 12
            return np.diag([i_xx, i_xx, mass * r * r / 2])
        sx, sy, sz = self.size
        return np.diag([mass * (sy ** 2 + sz ** 2), mass * (sx ** 2 + sz ** 2), mass * (sx ** 2 + sy ** 2)]) / 12

    def geometry(self) -> str:
        if self.kind == "cylinder":
            return f'<cylinder radius="{_num(self.size[0])}" length="{_num(self.size[1])}"/>'
        return f'<box size="{" ".join(_num(v) for v in self.size)}"/>'


def _segment_between(start: np.ndarray, end: np.ndarray, radius: float, rgba: str) -> List[_Solid]:
    """A cylinder from point ``start`` to point ``end`` (link frame), none if they coincide."""
    axis = end - start
    length = float(np.linalg.norm(axis))
    if length < 1e-6:
        return []
    z = axis / length
    helper = np.array([1.0, 0, 0]) if abs(z[0]) < 0.9 else np.array([0, 1.0, 0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    pose = np.eye(4)
    pose[:3, :3] = np.column_stack([x, np.cross(z, x), z])
    pose[:3, 3] = (start + end) / 2
    return [_Solid("cylinder", (radius, length), pose, rgba)]


def _inertial(solids: Sequence[_Solid], mass: float) -> str:
    """<inertial> of ``mass`` spread over ``solids`` by volume, about their common centre of mass."""
    volumes = np.array([s.volume() for s in solids])
    masses = mass * volumes / volumes.sum()
    centres = np.array([s.pose[:3, 3] for s in solids])
    com = (masses[:, None] * centres).sum(axis=0) / mass
    inertia = np.zeros((3, 3))
    for solid, m in zip(solids, masses):
        rot = solid.pose[:3, :3]
        r = solid.pose[:3, 3] - com
        inertia += rot @ solid.inertia_about_centre(m) @ rot.T + m * (r @ r * np.eye(3) - np.outer(r, r))
    i = inertia
    return (f'    <inertial>\n      <origin xyz="{" ".join(_num(v) for v in com)}" rpy="0 0 0"/>\n'
            f'      <mass value="{_num(mass)}"/>\n'
            f'      <inertia ixx="{_num(i[0, 0])}" ixy="{_num(i[0, 1])}" ixz="{_num(i[0, 2])}" '
            f'iyy="{_num(i[1, 1])}" iyz="{_num(i[1, 2])}" izz="{_num(i[2, 2])}"/>\n    </inertial>\n')


def _link(name: str, solids: Sequence[_Solid], mass: float) -> str:
    body = ""
    for solid in solids:
        material = "metal" if solid.rgba == METAL else "carbon"
        body += (f"    <visual>\n      {_origin(solid.pose)}\n      <geometry>{solid.geometry()}</geometry>\n"
                 f'      <material name="{material}"/>\n    </visual>\n'
                 f"    <collision>\n      {_origin(solid.pose)}\n      <geometry>{solid.geometry()}</geometry>\n"
                 "    </collision>\n")
    return f"  <link name={quoteattr(name)}>\n{body}{_inertial(solids, mass)}  </link>\n"


def _joint(name: str, kind: str, parent: str, child: str, origin: np.ndarray, axis=(0, 0, 1), limits=None,
           velocity=None, effort=None) -> str:
    text = (f"  <joint name={quoteattr(name)} type=\"{kind}\">\n    <parent link={quoteattr(parent)}/>\n"
            f"    <child link={quoteattr(child)}/>\n    {_origin(origin)}\n")
    if kind != "fixed":
        text += f'    <axis xyz="{" ".join(_num(v) for v in axis)}"/>\n'
        lim = f'effort="{_num(effort)}" velocity="{_num(velocity)}"'
        if limits is not None:
            lim = f'lower="{_num(limits[0])}" upper="{_num(limits[1])}" ' + lim
        text += f"    <limit {lim}/>\n"
    return text + "  </joint>\n"


def build_urdf(geometry: JacoGeometry) -> str:
    """URDF text of the Jaco described by ``geometry``."""
    rows = geometry.dh_table()
    p = PREFIX
    out = [f'<?xml version="1.0"?>\n<!-- Generated by jaco_description/scripts/generate_urdf from the DH model '
           f'"{geometry.name}" (jaco_description/dh_parameters.py). Do not edit by hand. -->\n'
           f'<robot name="{p}">\n  <material name="carbon"><color rgba="{CARBON}"/></material>\n'
           f'  <material name="metal"><color rgba="{METAL}"/></material>\n  <link name="root"/>\n']
    base_solids = [_Solid("cylinder", (0.05, BASE_HEIGHT), _trans(0, 0, BASE_HEIGHT / 2), CARBON)]
    out.append(_joint(f"{p}_joint_base", "fixed", "root", f"{p}_link_base", np.eye(4)))
    out.append(_link(f"{p}_link_base", base_solids, BASE_MASS))
    parent = f"{p}_link_base"
    # Joint k's origin (in link k-1): Tz(-s_{k-1}) F_{k-1} Rz(offset_k) Tz(s_k), s_k = shift of the joint frame along
    # its own axis (only joint 1 is lifted onto the base housing); rotations about z commute with the shifts.
    previous_fixed, previous_shift = np.eye(4), 0.0
    for k, row in enumerate(rows, start=1):
        shift = BASE_HEIGHT if k == 1 else 0.0
        origin = _trans(0, 0, -previous_shift) @ previous_fixed @ _rz(row.offset) @ _trans(0, 0, shift)
        link = f"{p}_link_{k}"
        limits = JOINT_LIMITS[k - 1]
        out.append(_joint(f"{p}_joint_{k}", "revolute" if limits else "continuous", parent, link, origin,
                          axis=(0, 0, row.sign), limits=limits, velocity=VELOCITY_LIMITS[k - 1],
                          effort=EFFORT_LIMITS[k - 1]))
        # Link k: the actuator drum on its axis, then the tube along the DH offsets d (along z) and a (along x).
        drum_radius, drum_length = DRUM[k - 1]
        solids = [_Solid("cylinder", (drum_radius, drum_length), np.eye(4), METAL)]
        start = np.array([0.0, 0.0, -shift])
        corner = np.array([0.0, 0.0, row.d - shift])
        end = np.array([row.a, 0.0, row.d - shift])
        if k == len(rows):  # the hand: the tube stops at the finger hinges, the space between fingers stays free
            hinge_plane = np.array([0.0, 0.0, row.d + math.copysign(FINGER_SETBACK, -row.d)])
            solids += _segment_between(start, hinge_plane, LINK_RADIUS[k - 1], CARBON)
            solids += _segment_between(hinge_plane * 0.8, hinge_plane, PALM_RADIUS, CARBON)
        else:
            solids += _segment_between(start, corner, LINK_RADIUS[k - 1], CARBON)
            solids += _segment_between(corner, end, LINK_RADIUS[k - 1], CARBON)
        out.append(_link(link, solids, ACTUATOR_MASS[k - 1] + STRUCTURE_MASS[k - 1]))
        parent, previous_fixed, previous_shift = link, _fixed_part(row), shift
    # The tool frame (DH frame 6) and the three fingers, all hung on link 6.
    tool_in_link6 = previous_fixed
    out.append(_joint(f"{p}_joint_end_effector", "fixed", f"{p}_link_6", f"{p}_end_effector", tool_in_link6))
    out.append(f'  <link name="{p}_end_effector"/>\n')
    for i, azimuth in enumerate(FINGER_AZIMUTH, start=1):
        # Hinge frame: z along the finger (tool forward, splayed outwards), x radially out, closing = about -y.
        hinge = tool_in_link6 @ _rz(azimuth) @ _trans(FINGER_RADIUS, 0, -FINGER_SETBACK) @ _ry(FINGER_SPLAY)
        finger = _Solid("box", (0.012, 0.022, FINGER_LENGTH), _trans(0, 0, FINGER_LENGTH / 2), CARBON)
        out.append(_joint(f"{p}_joint_finger_{i}", "revolute", f"{p}_link_6", f"{p}_link_finger_{i}", hinge,
                          axis=(0, -1, 0), limits=(0.0, FINGER_UPPER), velocity=FINGER_VELOCITY,
                          effort=FINGER_EFFORT))
        out.append(_link(f"{p}_link_finger_{i}", [finger], FINGER_MASS))
    out.append("</robot>\n")
    return "".join(out)
