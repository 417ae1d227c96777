"""Is a (finite) hand observation physically possible? A unit quaternion when the orientation is claimed, the palm
inside the camera's depth range and field of view, and no jump faster than a hand can move. Each refusal is one
line for the status, e.g. ``"hand quaternion norm 0.00: observation refused"``."""
from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np

from jaco_hand_teleop.hand_observation import HandObservation


@dataclass(frozen=True)
class HandPlausibilityLimits:
    """What a real hand in front of a real depth camera can do."""

    depth_range: Tuple[float, float]          # [m] palm z in the optical frame (the camera's working range)
    max_off_axis: Tuple[float, float]         # [rad] |atan(x/z)|, |atan(y/z)|: half the field of view (+ margin)
    max_speed: float                          # [m/s] palm speed between two observations
    position_noise: float                     # [m] jitter allowed on top of max_speed x the time between them
    quaternion_tolerance: float               # [1] allowed | |q| - 1 | of a claimed orientation
    orientation_min_confidence: float         # [0..1] the orientation is claimed (and used) from this confidence


class HandPlausibility:
    """:meth:`refusal` checks one observation against the limits and against the previous plausible one."""

    def __init__(self, limits: HandPlausibilityLimits):
        self.limits = limits
        self._previous: Optional[HandObservation] = None   # last observation inside range and view

    def reset(self) -> None:
        """Forget the previous observation (the next one is not checked for a jump)."""
        self._previous = None

    def refusal(self, hand: HandObservation) -> Optional[str]:
        """None when ``hand`` (present, finite) is plausible, else why not. A new observation that passes the
        static checks becomes the reference of the next jump check even when it is refused as a jump, so a hand
        that really moved far (a re-detection after a miss) is accepted again from its second frame."""
        lim = self.limits
        if hand.orientation_confidence >= lim.orientation_min_confidence:
            norm = float(np.linalg.norm(hand.orientation))
            if abs(norm - 1.0) > lim.quaternion_tolerance:
                return f"hand quaternion norm {norm:.2f}: observation refused"
        x, y, z = (float(v) for v in hand.position)
        if not lim.depth_range[0] <= z <= lim.depth_range[1]:
            return (f"hand at {z:.3g} m depth, outside the camera's range {lim.depth_range[0]:g}-"
                    f"{lim.depth_range[1]:g} m: observation refused")
        for axis, offset, limit in (("horizontally", x, lim.max_off_axis[0]), ("vertically", y, lim.max_off_axis[1])):
            angle = abs(float(np.arctan2(offset, z)))
            if angle > limit:
                return (f"hand {angle:.2f} rad off the optical axis {axis}, outside the field of view "
                        f"({limit:.2f} rad): observation refused")
        previous, self._previous = self._previous, hand
        if previous is None:
            return None
        dt = hand.stamp - previous.stamp
        jump = float(np.linalg.norm(np.asarray(hand.position, float) - np.asarray(previous.position, float)))
        if dt < 0.0:
            return f"hand observation stamp went back {-dt * 1e3:.0f} ms: observation refused"
        if jump > lim.max_speed * dt + lim.position_noise:
            return (f"hand jumped {jump * 1e3:.0f} mm in {dt * 1e3:.0f} ms (more than {lim.max_speed:g} m/s): "
                    f"observation refused")
        return None
