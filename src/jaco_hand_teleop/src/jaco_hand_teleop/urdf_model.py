"""A small, strict reader of URDF robot descriptions: links, joints, origins, axes and limits (pure Python)."""
import math
import xml.etree.ElementTree as ET
from collections import OrderedDict
from dataclasses import dataclass
from typing import Dict, List, Tuple

import numpy as np

from jaco_hand_teleop.errors import ModelError

JOINT_TYPES = ("revolute", "continuous", "prismatic", "fixed", "floating", "planar")
MOVABLE_TYPES = ("revolute", "continuous", "prismatic")


def rpy_to_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """3x3 rotation of URDF's fixed-axis roll/pitch/yaw [rad]: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr, cp, sp, cy, sy = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw), \
        math.sin(yaw)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


@dataclass(frozen=True)
class UrdfJoint:
    """One ``<joint>``: the transform parent link -> joint frame, the motion axis (in the joint frame) and limits."""

    name: str
    type: str            # one of JOINT_TYPES
    parent: str          # parent link name
    child: str           # child link name
    origin: np.ndarray   # 4x4 homogeneous transform parent link frame -> joint (= child link) frame at q = 0
    axis: np.ndarray     # unit 3-vector in the joint frame
    lower: float         # [rad | m]; -inf for continuous joints; the narrower of <limit> and <safety_controller>
    upper: float         # [rad | m]; +inf for continuous joints; soft_lower_limit / soft_upper_limit
    velocity: float      # [rad/s | m/s]; +inf when the URDF gives none
    effort: float        # [N m | N]; +inf when the URDF gives none

    @property
    def movable(self) -> bool:
        return self.type in MOVABLE_TYPES


@dataclass(frozen=True)
class UrdfModel:
    """The kinematic tree of a URDF."""

    name: str
    links: Tuple[str, ...]
    joints: "OrderedDict[str, UrdfJoint]"

    def _parent_joints(self) -> Dict[str, UrdfJoint]:
        return {j.child: j for j in self.joints.values()}

    def root_links(self) -> List[str]:
        children = {j.child for j in self.joints.values()}
        return [link for link in self.links if link not in children]

    def path(self, base: str, tip: str) -> List[UrdfJoint]:
        """Joints from ``base`` down to ``tip`` (base first). Raises ModelError when a link is missing or ``tip``
        does not hang below ``base``."""
        for role, link in (("base", base), ("tip", tip)):
            if link not in self.links:
                raise ModelError(f"{role} link {link!r} is not in robot {self.name!r}; its links are: "
                                 + ", ".join(self.links))
        parents = self._parent_joints()
        chain: List[UrdfJoint] = []
        link = tip
        while link != base:
            joint = parents.get(link)
            if joint is None:
                raise ModelError(f"tip link {tip!r} is not below base link {base!r} in robot {self.name!r} "
                                 f"(the root of {tip!r} is {link!r})")
            chain.append(joint)
            link = joint.parent
        return list(reversed(chain))


def _floats(text: str, count: int, what: str) -> np.ndarray:
    try:
        values = np.array([float(v) for v in text.split()], dtype=float)
    except ValueError:
        raise ModelError(f"{what}: expected {count} numbers, got {text!r}") from None
    if values.shape != (count,) or not np.all(np.isfinite(values)):
        raise ModelError(f"{what}: expected {count} finite numbers, got {text!r}")
    return values


def _origin(element, what: str) -> np.ndarray:
    transform = np.eye(4)
    origin = element.find("origin")
    if origin is not None:
        xyz = _floats(origin.get("xyz", "0 0 0"), 3, f"{what} origin xyz")
        rpy = _floats(origin.get("rpy", "0 0 0"), 3, f"{what} origin rpy")
        transform[:3, :3] = rpy_to_matrix(*rpy)
        transform[:3, 3] = xyz
    return transform


def _limit_value(limit, key: str, default: float, what: str) -> float:
    text = limit.get(key) if limit is not None else None
    if text is None:
        return default
    try:
        return float(text)
    except ValueError:
        raise ModelError(f"{what}: limit {key}={text!r} is not a number") from None


def _joint(element) -> UrdfJoint:
    name = element.get("name")
    if not name:
        raise ModelError("a <joint> has no name")
    what = f"joint {name!r}"
    jtype = element.get("type")
    if jtype not in JOINT_TYPES:
        raise ModelError(f"{what}: type {jtype!r} is not one of " + ", ".join(JOINT_TYPES))
    parent, child = element.find("parent"), element.find("child")
    if parent is None or child is None or not parent.get("link") or not child.get("link"):
        raise ModelError(f"{what}: needs <parent link=...> and <child link=...>")
    axis = np.array([1.0, 0.0, 0.0])
    if element.find("axis") is not None:
        axis = _floats(element.find("axis").get("xyz", "1 0 0"), 3, f"{what} axis")
    norm = np.linalg.norm(axis)
    if jtype in MOVABLE_TYPES and norm < 1e-9:
        raise ModelError(f"{what}: axis is zero")
    axis = axis / norm if norm > 0 else axis
    limit = element.find("limit")
    if jtype in ("revolute", "prismatic") and limit is None:
        raise ModelError(f"{what}: a {jtype} joint needs a <limit lower upper effort velocity>")
    if jtype == "continuous":
        lower, upper = -math.inf, math.inf
    elif jtype in ("revolute", "prismatic"):
        lower = _limit_value(limit, "lower", 0.0, what)
        upper = _limit_value(limit, "upper", 0.0, what)
        safety = element.find("safety_controller")   # soft limits inside the hard ones (e.g. the Franka Panda)
        lower = max(lower, _limit_value(safety, "soft_lower_limit", lower, what))
        upper = min(upper, _limit_value(safety, "soft_upper_limit", upper, what))
        if lower > upper:
            raise ModelError(f"{what}: limit lower={lower} is above upper={upper}")
    else:
        lower, upper = 0.0, 0.0
    velocity = _limit_value(limit, "velocity", math.inf, what)
    effort = _limit_value(limit, "effort", math.inf, what)
    if velocity <= 0:  # URDF writers use 0 for "not given"
        velocity = math.inf
    if effort <= 0:
        effort = math.inf
    return UrdfJoint(name=name, type=jtype, parent=parent.get("link"), child=child.get("link"),
                     origin=_origin(element, what), axis=axis, lower=lower, upper=upper, velocity=velocity,
                     effort=effort)


def parse_urdf(xml_text: str) -> UrdfModel:
    """Parse URDF text. Raises ModelError naming the first problem (malformed XML, bad joint, unknown link)."""
    try:
        root = ET.fromstring(xml_text)
    except ET.ParseError as exc:
        raise ModelError(f"malformed URDF: {exc}") from None
    if root.tag != "robot":
        raise ModelError(f"malformed URDF: root element is <{root.tag}>, expected <robot>")
    links = tuple(link.get("name") for link in root.findall("link"))
    if not links or any(not name for name in links):
        raise ModelError("malformed URDF: no links, or a <link> without a name")
    if len(set(links)) != len(links):
        duplicate = next(name for name in links if links.count(name) > 1)
        raise ModelError(f"malformed URDF: link {duplicate!r} is defined twice")
    joints: "OrderedDict[str, UrdfJoint]" = OrderedDict()
    children = set()
    for element in root.findall("joint"):
        joint = _joint(element)
        if joint.name in joints:
            raise ModelError(f"malformed URDF: joint {joint.name!r} is defined twice")
        for role, link in (("parent", joint.parent), ("child", joint.child)):
            if link not in links:
                raise ModelError(f"joint {joint.name!r}: {role} link {link!r} is not defined; links are: "
                                 + ", ".join(links))
        if joint.child in children:
            raise ModelError(f"malformed URDF: link {joint.child!r} has two parent joints")
        children.add(joint.child)
        joints[joint.name] = joint
    return UrdfModel(name=root.get("name", ""), links=links, joints=joints)


def load_urdf_file(path: str) -> UrdfModel:
    """Read and parse the URDF file at ``path``."""
    try:
        with open(path, encoding="utf-8") as stream:
            text = stream.read()
    except OSError as exc:
        raise ModelError(f"cannot read URDF {path}: {exc.strerror}") from None
    return parse_urdf(text)
