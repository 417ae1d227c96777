"""Conversion between the core's :class:`HandObservation` and the ``jaco_hand_teleop/HandObservation`` message.

Imports message classes only (genpy), not rospy, so it is usable and testable without a roscore."""
from typing import Optional

import genpy
import numpy as np

from jaco_hand_teleop.hand_observation import HandObservation
from jaco_hand_teleop.msg import HandObservation as HandObservationMsg


def to_msg(obs: HandObservation, frame_id: str, stamp: Optional[genpy.Time] = None) -> HandObservationMsg:
    """Message for ``obs`` in ``frame_id`` (the camera's optical frame). ``stamp``, when given, is used verbatim
    (pass the image's header stamp: ``obs.stamp`` as float seconds loses nanoseconds at today's epoch)."""
    msg = HandObservationMsg()
    msg.header.stamp = stamp if stamp is not None else genpy.Time.from_sec(max(0.0, float(obs.stamp)))
    msg.header.frame_id = frame_id
    msg.present = bool(obs.present)
    p = np.asarray(obs.position, float)
    q = np.asarray(obs.orientation, float)
    msg.palm.position.x, msg.palm.position.y, msg.palm.position.z = (float(v) for v in p)
    msg.palm.orientation.x, msg.palm.orientation.y, msg.palm.orientation.z, msg.palm.orientation.w = \
        (float(v) for v in q)
    msg.orientation_confidence = float(obs.orientation_confidence)
    msg.u = int(np.clip(obs.u, 0, 65535))
    msg.v = int(np.clip(obs.v, 0, 65535))
    msg.open = bool(obs.is_open)
    msg.open_confidence = float(obs.open_confidence)
    msg.confidence = float(obs.confidence)
    return msg


def from_msg(msg: HandObservationMsg, received: Optional[float] = None) -> HandObservation:
    """Core observation for ``msg`` (frame: the message's header.frame_id, which the caller checks), which arrived
    at local time ``received`` [s] (None = unknown)."""
    p, q = msg.palm.position, msg.palm.orientation
    return HandObservation(
        stamp=msg.header.stamp.to_sec(), present=bool(msg.present),
        position=np.array([p.x, p.y, p.z], float), orientation=np.array([q.x, q.y, q.z, q.w], float),
        orientation_confidence=float(msg.orientation_confidence), is_open=bool(msg.open),
        open_confidence=float(msg.open_confidence), confidence=float(msg.confidence), u=int(msg.u), v=int(msg.v),
        received=received)
