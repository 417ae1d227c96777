"""Denavit-Hartenberg models of the Kinova Jaco 6-DOF arms (standard DH: T = Rz(theta) Tz(d) Tx(a) Rx(alpha)).

Model angle theta_k = sign_k * q_k + offset_k, where q is the Kinova API actuator angle [rad]. Lengths [m].
Three parameter sets:

* ``JACO2`` - Kinova's published Jaco2 6-DOF curved-wrist parameters (the j2n6s300 of Kinova's ROS driver),
* ``JACO_V1`` - Kinova's Jaco v1 (2013 document): D4 = D5 = 0.0743, D6 = 0.1687, theta6 offset 5*pi/9,
* ``THESIS`` - the table exactly as printed in thesis no. 3962 (wrist angle a = 11*pi/72, the d5b typo). It puts
  the tool 37-63 mm away from the real arm's: use it only to reproduce the thesis's figures.
"""
import math
from dataclasses import dataclass
from typing import Tuple


@dataclass(frozen=True)
class DhRow:
    """One row of a standard DH table; joint k rotates by theta = sign * q + offset about the previous z."""

    alpha: float   # [rad]
    a: float       # [m]
    d: float       # [m]
    offset: float  # [rad] theta offset
    sign: float    # +1 or -1: direction of the API angle relative to the DH angle


@dataclass(frozen=True)
class JacoGeometry:
    """Construction parameters of a Jaco 6-DOF arm [m, rad]."""

    name: str
    D1: float
    D2: float
    D3: float
    D4: float
    D5: float
    D6: float
    e2: float
    wrist_angle: float      # aa [rad]: half of the 2*aa bend of each wrist segment
    theta6_offset: float    # [rad]
    thesis_d5b: bool = False  # use the thesis's printed d5b = D4 + D5 sin(aa)/sin(2aa) (a typo) instead of Kinova's

    def dh_table(self) -> Tuple[DhRow, ...]:
        aa = self.wrist_angle
        ratio = math.sin(aa) / math.sin(2 * aa)
        d4b = self.D3 + self.D4 * ratio
        d5b = self.D4 + self.D5 * ratio if self.thesis_d5b else (self.D4 + self.D5) * ratio
        d6b = self.D6 + self.D5 * ratio
        pi = math.pi
        return (
            DhRow(alpha=pi / 2, a=0.0, d=self.D1, offset=0.0, sign=-1.0),
            DhRow(alpha=pi, a=self.D2, d=0.0, offset=-pi / 2, sign=1.0),
            DhRow(alpha=pi / 2, a=0.0, d=-self.e2, offset=pi / 2, sign=1.0),
            DhRow(alpha=2 * aa, a=0.0, d=-d4b, offset=0.0, sign=1.0),
            DhRow(alpha=2 * aa, a=0.0, d=-d5b, offset=-pi, sign=1.0),
            DhRow(alpha=pi, a=0.0, d=-d6b, offset=self.theta6_offset, sign=1.0),
        )


JACO2 = JacoGeometry(name="j2n6s300", D1=0.2755, D2=0.4100, D3=0.2073, D4=0.0741, D5=0.0741, D6=0.1600,
                     e2=0.0098, wrist_angle=math.pi / 6, theta6_offset=math.pi / 2)
JACO_V1 = JacoGeometry(name="jaco_v1", D1=0.2755, D2=0.4100, D3=0.2073, D4=0.0743, D5=0.0743, D6=0.1687,
                       e2=0.0098, wrist_angle=math.pi / 6, theta6_offset=5 * math.pi / 9)
THESIS = JacoGeometry(name="thesis", D1=0.2755, D2=0.4100, D3=0.2073, D4=0.0743, D5=0.0743, D6=0.1687,
                      e2=0.0098, wrist_angle=11 * math.pi / 72, theta6_offset=5 * math.pi / 9, thesis_d5b=True)

VARIANTS = {g.name: g for g in (JACO2, JACO_V1, THESIS)}

# Kinova's joint limits (URDF of kinova-ros): joints 1, 4, 5, 6 continuous.
JOINT_LIMITS = (None, (0.8203, 5.4629), (0.3316, 5.9516), None, None, None)   # [rad]
VELOCITY_LIMITS = (0.628, 0.628, 0.628, 0.838, 0.838, 0.838)                   # [rad/s]
EFFORT_LIMITS = (30.5, 30.5, 30.5, 6.8, 6.8, 6.8)   # [N m] K-75+ and K-58 peak torque (26 / 7 N m, +margin)
HOME = (4.8047, 2.9248, 1.0020, 4.2032, 1.4458, 1.3233)                        # [rad] Kinova's home pose
