"""What the synthetic camera sees: a hand pose, the user's arm, torso and head, and a furnished living room.

All positions are in the camera optical frame (x right, y down, z forward) [m]. The defaults are a typical
living room: the user stands about 1.1 m from the camera, right hand raised in front, wall 3.2 m away.
"""
import math
from dataclasses import dataclass, field
from typing import List, Optional, Tuple

import numpy as np
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.camera.hand_model import PALM_HALF_THICKNESS, hand_primitives, wrist_point
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH, CameraIntrinsics
from jaco_hand_teleop.camera.primitives import AxisBox, Capsule, Ellipsoid, EllipticFrustum, Part, Vec3

# Palm facing the camera, fingers up: palm x = -y_cam, palm y = -x_cam, palm z = -z_cam.
FACING_CAMERA = (math.sqrt(0.5), -math.sqrt(0.5), 0.0, 0.0)

FOREARM_LENGTH = 0.26      # [m] wrist to elbow
FOREARM_WRIST_SEMI_AXES = (0.029, PALM_HALF_THICKNESS)   # [m] half-width (across the palm), half-thickness (along
                                                         # the palm normal) at the wrist: no thicker than the palm
FOREARM_TAPER = 1.3        # forearm half-width and half-thickness at the elbow / at the wrist
UPPER_ARM_RADIUS = 0.042   # [m]
TORSO_SEMI_AXES = (0.19, 0.30, 0.12)   # [m] half width, half height, half depth
HEAD_SEMI_AXES = (0.080, 0.110, 0.095)  # [m]
SHOULDER_IN_TORSO = (-0.16, -0.24, 0.0)  # [m] right shoulder relative to the torso centre (camera axes)
HEAD_ABOVE_TORSO = 0.43    # [m] torso centre to head centre, upwards
ELBOW_CLEARANCE = 0.04     # [m] elbow half-thickness kept clear of the torso surface
WRIST_EXTENSION_RANGE_DEG = (-75.0, 70.0)   # [deg] flexion (< 0, palm towards the forearm) .. extension (> 0)
WRIST_DEVIATION_RANGE_DEG = (-35.0, 20.0)   # [deg] ulnar (< 0, towards the little finger) .. radial (> 0)
MAX_POSE_DRAWS = 1000      # random_scene gives up (ValueError) when no drawn arm pose fits the wrist ranges

LIVING_ROOM_FURNITURE = (
    AxisBox(centre=(1.05, 0.62, 2.6), half_size=(0.55, 0.33, 0.45)),    # sofa, right
    AxisBox(centre=(-1.2, 0.20, 2.9), half_size=(0.30, 0.75, 0.20)),    # shelf, left
    AxisBox(centre=(0.55, 0.72, 1.7), half_size=(0.30, 0.23, 0.25)),    # low table
)


@dataclass(frozen=True)
class HandPose:
    """Palm centre ``position`` [m], palm frame ``orientation`` (quaternion x, y, z, w; z = palm normal out of the
    palm, x = towards the middle finger), ``openness`` 0 = fist .. 1 = open, all in the camera frame."""

    position: Vec3 = (0.0, 0.0, 0.7)
    orientation: Tuple[float, float, float, float] = FACING_CAMERA
    openness: float = 1.0

    @property
    def is_open(self) -> bool:
        """True for an open hand (openness >= 0.5)."""
        return self.openness >= 0.5


@dataclass(frozen=True)
class Scene:
    """One instant of the synthetic world. ``hand`` None = no hand in view (the body may still be there)."""

    hand: Optional[HandPose] = field(default_factory=HandPose)
    forearm: bool = True
    forearm_direction: Optional[Vec3] = None      # unit vector wrist -> elbow; None = down/back (0, 0.6, 0.8)
    torso: bool = True
    torso_depth_offset: float = 0.40              # [m] palm centre to the torso's front, along z
    torso_lateral_offset: Tuple[float, float] = (0.18, 0.30)  # [m] torso centre minus palm centre, camera x/y
    body_position: Vec3 = (0.15, 0.30, 1.2)       # [m] torso front centre when there is no hand
    body_anchor: Optional[Vec3] = None            # [m] palm position the torso is placed from (None: the hand's
                                                  # own): set it to keep the body still while the hand moves
    head: bool = True
    furniture: bool = True
    furniture_boxes: Tuple[AxisBox, ...] = LIVING_ROOM_FURNITURE
    room: bool = True
    wall_distance: float = 3.2                    # [m] back wall, along z
    floor_height: float = 1.0                     # [m] floor below the camera (along +y)
    side_wall_x: float = 1.9                      # [m] side walls at x = +/- this


def torso_centre(scene: Scene) -> Tuple[float, float, float]:
    """Centre of the torso ellipsoid [m] (camera frame)."""
    if scene.body_anchor is not None:
        front = np.asarray(scene.body_anchor, float)
    elif scene.hand is not None:
        front = np.asarray(scene.hand.position, float)
    else:
        return tuple(float(c) for c in np.asarray(scene.body_position, float) + (0.0, 0.0, TORSO_SEMI_AXES[2]))
    offset = (scene.torso_lateral_offset[0], scene.torso_lateral_offset[1],
              scene.torso_depth_offset + TORSO_SEMI_AXES[2])
    return tuple(float(c) for c in front + offset)


def person_primitives(centre: Tuple[float, float, float], torso: bool, head: bool) -> List:
    """Torso (centred at ``centre`` [m]) and head primitives."""
    prims = []
    if torso:
        prims.append(Ellipsoid(np.array(centre), np.eye(3), np.array(TORSO_SEMI_AXES), Part.TORSO))
    if head:
        head_centre = np.array(centre) + np.array([0.0, -HEAD_ABOVE_TORSO, 0.0])
        prims.append(Ellipsoid(head_centre, np.eye(3), np.array(HEAD_SEMI_AXES), Part.HEAD))
    return prims


def _forearm(hand: "HandPose", direction: np.ndarray) -> EllipticFrustum:
    """The forearm from the wrist along ``direction`` (unit, wrist -> elbow, camera frame): flat in the plane of
    the palm (wide across the fingers' direction, as thick as the palm at the wrist) and growing by FOREARM_TAPER
    towards the elbow on the back of the hand's side only, so that with a straight wrist its front stays in the
    palm's surface plane. A forearm along the palm normal (no real wrist bends that far) is wide across the
    fingers' direction instead."""
    palm = Rotation.from_quat(hand.orientation).as_matrix()
    across = np.cross(palm[:, 2], direction)
    if np.linalg.norm(across) < 1e-6:
        across = np.cross(palm[:, 0], direction)
    across /= np.linalg.norm(across)
    front = np.cross(direction, across)                   # unit, palm normal side, perpendicular to the forearm
    wrist = wrist_point(hand.position, hand.orientation)
    back_shift = (FOREARM_TAPER - 1.0) * FOREARM_WRIST_SEMI_AXES[1]   # [m] the elbow end's extra half-thickness
    elbow = wrist + FOREARM_LENGTH * direction - back_shift * front
    return EllipticFrustum(wrist, elbow, across, FOREARM_WRIST_SEMI_AXES, FOREARM_TAPER, Part.FOREARM)


def limb_primitives(scene: Scene) -> List:
    """The hand, forearm and upper arm primitives of ``scene`` (empty without a hand)."""
    h = scene.hand
    if h is None:
        return []
    prims = hand_primitives(h.position, h.orientation, h.openness)
    if scene.forearm:
        direction = np.asarray(scene.forearm_direction if scene.forearm_direction is not None
                               else (0.0, 0.6, 0.8), float)
        direction = direction / np.linalg.norm(direction)
        forearm = _forearm(h, direction)
        prims.append(forearm)
        if scene.torso:
            shoulder = np.array(torso_centre(scene)) + np.array(SHOULDER_IN_TORSO)
            prims.append(Capsule(forearm.p1, shoulder, UPPER_ARM_RADIUS, Part.UPPER_ARM))
    return prims


def body_primitives(scene: Scene) -> List:
    """Every primitive of the person in ``scene``: hand, arm, torso and head (the room is rendered apart)."""
    return limb_primitives(scene) + person_primitives(torso_centre(scene), scene.torso, scene.head)


def wrist_angles(orientation, forearm_direction) -> Tuple[float, float]:
    """(extension, radial deviation) [rad] of the wrist of a hand with palm frame ``orientation`` (quaternion
    x, y, z, w) whose forearm points along ``forearm_direction`` (wrist -> elbow), both in the camera frame. With
    u = elbow -> wrist in the palm frame: extension = atan2(u.z, u.x) (> 0: the back of the hand bends towards the
    forearm; the default Scene's "stop" pose is 53 deg), radial deviation = atan2(-u.y, u.x) (> 0: towards the
    thumb)."""
    u = -Rotation.from_quat(orientation).as_matrix().T @ np.asarray(forearm_direction, float)
    return math.atan2(u[2], u[0]), math.atan2(-u[1], u[0])


def wrist_in_range(orientation, forearm_direction) -> bool:
    """True when wrist_angles lie within WRIST_EXTENSION_RANGE_DEG and WRIST_DEVIATION_RANGE_DEG."""
    extension, deviation = np.degrees(wrist_angles(orientation, forearm_direction))
    return (WRIST_EXTENSION_RANGE_DEG[0] <= extension <= WRIST_EXTENSION_RANGE_DEG[1]
            and WRIST_DEVIATION_RANGE_DEG[0] <= deviation <= WRIST_DEVIATION_RANGE_DEG[1])


def _tilted(rng: np.random.Generator, max_angle_deg: float) -> Tuple[float, float, float, float]:
    angles = rng.uniform(-max_angle_deg, max_angle_deg, 3)   # about camera x (pitch), y (yaw), z (roll)
    rot = Rotation.from_euler("xyz", angles, degrees=True) * Rotation.from_quat(FACING_CAMERA)
    return tuple(float(v) for v in rot.as_quat())


def _arm_pose(rng: np.random.Generator, max_angle_deg: float, forearm_toward_camera_deg: float,
              forearm_away_deg: float = 55.0):
    """Palm orientation and forearm direction (wrist -> elbow), drawn together until the wrist is in range:
    each draw takes the forearm's elevation (-``forearm_toward_camera_deg`` .. ``forearm_away_deg`` [deg] from
    straight down), its sideways component and the palm's three tilt angles, in this order, so a seed gives the
    same poses."""
    for _ in range(MAX_POSE_DRAWS):
        elevation = np.radians(rng.uniform(-forearm_toward_camera_deg, forearm_away_deg))  # > 0: backwards
        side = rng.uniform(-0.4, 0.4)
        direction = (float(side), float(np.cos(elevation)), float(np.sin(elevation)))
        orientation = _tilted(rng, max_angle_deg)
        if wrist_in_range(orientation, direction):
            return orientation, direction
    raise ValueError(f"no palm tilt up to {max_angle_deg} deg with a forearm from {forearm_toward_camera_deg} deg "
                     f"towards the camera to {forearm_away_deg} deg away fits the wrist ranges (extension {WRIST_EXTENSION_RANGE_DEG} deg, "
                     f"deviation {WRIST_DEVIATION_RANGE_DEG} deg) in {MAX_POSE_DRAWS} draws")


def random_scene(rng: np.random.Generator, distance=(0.5, 1.2), max_angle_deg: float = 40.0,
                 p_absent: float = 0.1, p_closed: float = 0.5, p_partial: float = 0.1,
                 torso_depth=(0.05, 0.6), forearm_toward_camera_deg: float = 45.0,
                 intrinsics: CameraIntrinsics = KINECT_V1_DEPTH, forearm_away_deg: float = 55.0) -> Scene:
    """A random scene for tests and benchmarks.

    The palm centre lies in the image at ``distance`` [m] (a range), tilted up to ``max_angle_deg`` about each
    camera axis; with ``p_partial`` it lies within 25 px of the image border (fingers or palm cut off); it is a
    fist (openness 0..0.15) with ``p_closed``, else open (0.85..1). With ``p_absent`` there is no hand (half of
    those scenes still show the body). The forearm points down and back (up to 55 deg from straight down), or up
    to ``forearm_toward_camera_deg`` towards the camera (``forearm_away_deg`` > 55 with a negative
    ``forearm_toward_camera_deg``: the hand points at the camera, the forearm going back), sideways up to about
    22 deg; palm tilt and forearm are
    drawn together and redrawn until the wrist lies within its anatomical ranges (WRIST_EXTENSION_RANGE_DEG,
    WRIST_DEVIATION_RANGE_DEG: see wrist_angles), so the extreme tilts come with the forearms a wrist allows. The
    torso front is ``torso_depth`` [m] behind the palm, or farther when the elbow would otherwise be inside the
    torso (see elbow_clear_torso_depth).
    """
    furniture = bool(rng.random() < 0.8)
    if rng.random() < p_absent:
        body = bool(rng.random() < 0.5)
        return Scene(hand=None, torso=body, head=body, furniture=furniture,
                     body_position=(float(rng.uniform(-0.3, 0.3)), float(rng.uniform(0.1, 0.4)),
                                    float(rng.uniform(0.8, 1.6))))
    z = float(rng.uniform(*distance))
    if rng.random() < p_partial:
        edge = int(rng.integers(4))
        u = rng.uniform(0, 25) if edge == 0 else intrinsics.width - 1 - rng.uniform(0, 25) if edge == 1 \
            else rng.uniform(0, intrinsics.width - 1)
        v = rng.uniform(0, 25) if edge == 2 else intrinsics.height - 1 - rng.uniform(0, 25) if edge == 3 \
            else rng.uniform(0, intrinsics.height - 1)
    else:
        u = rng.uniform(0.2, 0.8) * intrinsics.width
        v = rng.uniform(0.2, 0.8) * intrinsics.height
    position = tuple(float(c) for c in intrinsics.back_project(u, v, z))
    closed = rng.random() < p_closed
    openness = float(rng.uniform(0.0, 0.15) if closed else rng.uniform(0.85, 1.0))
    orientation, direction = _arm_pose(rng, max_angle_deg, forearm_toward_camera_deg, forearm_away_deg)
    hand = HandPose(position, orientation, openness)
    depth_offset = float(rng.uniform(*torso_depth))
    lateral_offset = (float(rng.uniform(0.1, 0.3)), float(rng.uniform(0.2, 0.4)))
    return Scene(hand=hand, forearm_direction=direction,
                 torso_depth_offset=max(depth_offset, elbow_clear_torso_depth(hand, direction, lateral_offset)),
                 torso_lateral_offset=lateral_offset, head=bool(rng.random() < 0.9), furniture=furniture)


def elbow_clear_torso_depth(hand: HandPose, forearm_direction: Vec3, lateral_offset: Tuple[float, float]) -> float:
    """The smallest torso_depth_offset [m] that keeps the elbow (with the forearm's thickness) in front of the
    torso: a nearer torso would have the forearm end inside the body."""
    elbow = _forearm(hand, np.asarray(forearm_direction, float) / np.linalg.norm(forearm_direction)).p1
    semi = np.array(TORSO_SEMI_AXES) + ELBOW_CLEARANCE
    centre_xy = np.asarray(hand.position[:2], float) + lateral_offset
    inside = 1.0 - float(np.sum(((elbow[:2] - centre_xy) / semi[:2]) ** 2))
    if inside <= 0.0:
        return 0.0  # the elbow is beside the torso: any depth
    front_to_centre = TORSO_SEMI_AXES[2]
    return float(elbow[2] + semi[2] * np.sqrt(inside) - front_to_centre - hand.position[2])

