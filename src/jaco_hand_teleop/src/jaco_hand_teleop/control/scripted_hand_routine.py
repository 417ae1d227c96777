"""A scripted hand for running the whole loop before (or without) the detector: absent, then hold still (engage),
move along x, y and z of the camera's optical frame and back, close the fist, open it; optionally pick something
up (reach, settle, grasp with a fist, lift, release); leave; repeat."""
from dataclasses import dataclass
from typing import List, Tuple

import numpy as np

from jaco_hand_teleop.config_loading import param
from jaco_hand_teleop.hand_observation import HandObservation


@dataclass(frozen=True)
class ScriptedHandConfig:
    """Parameters of the scripted_hand node (config/scripted_hand.yaml)."""

    rate_hz: float = param(30.0, unit="Hz", low=1.0, high=200.0)
    frame_id: str = param("camera_depth_optical_frame")
    start: Tuple[float, ...] = param((0.0, 0.0, 0.8), unit="m", length=3, low=-5.0, high=5.0)
    amplitude: float = param(0.1, unit="m", low=0.0, high=1.0)
    move_time: float = param(3.0, unit="s", low=0.1, high=60.0, low_open=True)
    absent_time: float = param(1.0, unit="s", low=0.0, high=60.0)
    hold_time: float = param(1.5, unit="s", low=0.0, high=60.0)
    fist_time: float = param(1.5, unit="s", low=0.0, high=60.0)
    loop: bool = param(True)
    pick_offset: Tuple[float, ...] = param((0.0, 0.0, 0.0), unit="m", length=3, low=-1.0, high=1.0,
                                           doc="palm move from start to the grasp; all zero = no pick phases")
    lift_height: float = param(0.0, unit="m", low=0.0, high=1.0, doc="palm rise (optical -y) after the grasp")

    @property
    def picks(self) -> bool:
        return any(v != 0.0 for v in self.pick_offset)


def _phases(cfg: ScriptedHandConfig) -> List[Tuple[str, float]]:
    """(name, duration [s]) of the routine in order."""
    phases = [("absent", cfg.absent_time), ("hold", cfg.hold_time), ("x", cfg.move_time), ("y", cfg.move_time),
              ("z", cfg.move_time), ("fist", cfg.fist_time), ("open", cfg.fist_time)]
    if cfg.picks:
        phases += [("reach", cfg.move_time), ("settle", cfg.hold_time), ("grasp", cfg.fist_time),
                   ("lift", cfg.move_time), ("release", cfg.fist_time)]
    return phases + [("leave", cfg.absent_time)]


def _ease(fraction: float) -> float:
    """(1 - cos)/2 easing of ``fraction`` in [0, 1]: starts and ends at rest."""
    return 0.5 * (1.0 - np.cos(np.pi * fraction))


def routine_duration(cfg: ScriptedHandConfig) -> float:
    """Length of one pass of the routine [s]."""
    return sum(d for _, d in _phases(cfg))


def scripted_hand(t: float, stamp: float, cfg: ScriptedHandConfig) -> Tuple[str, HandObservation]:
    """(phase name, observation stamped ``stamp`` [s]) at ``t`` [s] since the routine started. Each move is an
    excursion ``amplitude`` [m] out and back along one optical axis, shaped (1 - cos)/2: it starts and ends at rest."""
    elapsed = t % routine_duration(cfg) if cfg.loop else min(t, routine_duration(cfg))
    for name, duration in _phases(cfg):
        if elapsed < duration or name == "leave":
            break
        elapsed -= duration
    if name in ("absent", "leave"):
        return name, HandObservation.absent(stamp)
    position = np.array(cfg.start, float)
    if name in ("x", "y", "z"):
        axis = "xyz".index(name)
        position[axis] += cfg.amplitude * 0.5 * (1.0 - np.cos(2.0 * np.pi * elapsed / cfg.move_time))
    pick = position + np.array(cfg.pick_offset, float)
    lifted = pick - np.array([0.0, cfg.lift_height, 0.0])
    if name == "reach":
        position = position + _ease(elapsed / cfg.move_time) * (pick - position)
    elif name in ("settle", "grasp"):     # settle: open hand still over the object, so the tool can catch up
        position = pick
    elif name == "lift":
        position = pick + _ease(elapsed / cfg.move_time) * (lifted - pick)
    elif name == "release":
        position = lifted
    return name, HandObservation(stamp=stamp, present=True, position=position,
                                 is_open=name not in ("fist", "grasp", "lift"), open_confidence=1.0, confidence=1.0)
