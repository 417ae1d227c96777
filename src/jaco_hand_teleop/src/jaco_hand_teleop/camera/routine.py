"""The demo's scripted routine as camera scenes: the scripted hand (control.scripted_hand_routine: absent, hold
still to engage, moves along x, y, z, fist, open, leave) rendered as a person in the living room.

The person stands still while the hand moves; while the routine has no hand the person is still there, arm
lowered (a body alone must not look like a hand).
"""
from dataclasses import replace
from typing import Tuple

from jaco_hand_teleop.camera.hand_scene import FACING_CAMERA, HandPose, Scene
from jaco_hand_teleop.control.scripted_hand_routine import ScriptedHandConfig, scripted_hand


def routine_scene(t: float, routine: ScriptedHandConfig, base: Scene = Scene()) -> Tuple[str, Scene]:
    """(phase name, scene) ``t`` [s] after the routine started; ``base`` gives the body and the room."""
    phase, obs = scripted_hand(t, 0.0, routine)
    if not obs.present:
        start = routine.start
        body = (start[0] + base.torso_lateral_offset[0], start[1] + base.torso_lateral_offset[1],
                start[2] + base.torso_depth_offset)
        return phase, replace(base, hand=None, body_position=body)
    hand = HandPose(position=tuple(float(c) for c in obs.position), orientation=FACING_CAMERA,
                    openness=1.0 if obs.is_open else 0.0)
    return phase, replace(base, hand=hand, body_anchor=tuple(routine.start))   # the arm moves, the body stays
