"""The regulator's state, numbered exactly as the constants of ``jaco_hand_teleop/TeleopStatus``."""
import enum


class TeleopState(enum.IntEnum):
    """What the regulator is doing; ``label`` is the text published as ``state_name``."""

    IDLE = 0          # no hand, nothing engaged
    ENGAGING = 1      # hand present, waiting for it to hold still for the dwell time
    TRACKING = 2      # engaged, tool follows the palm displacement
    JOYSTICK = 3      # engaged, tool moves along the palm's offset from the sphere centre
    HAND_LOST = 4     # engaged hand lost or its observations stale: controlled stop
    SINGULARITY = 5   # engaged, slowing down near a singularity
    JOINT_LIMIT = 6   # engaged, motion of some joint stopped at its limit margin
    ERROR = 7         # unusable input (NaN, missing joint state): controlled stop

    @property
    def label(self) -> str:
        """Lower-case name, e.g. ``"hand_lost"``."""
        return self.name.lower()
