"""Shared fixtures of the hardware-interface tests: a small 3-joint arm with one finger, and an in-memory backend."""
import numpy as np

from jaco_hand_teleop.urdf_model import parse_urdf
from jaco_hw_interface.robot_hw import RobotHW
from jaco_hw_interface.robot_limits import RobotLimits

ARM = ("shoulder", "elbow", "wrist")
FINGER = ("finger",)


def _link(name, length=0.3):
    return (f'<link name="{name}"><visual><geometry><box size="0.04 0.04 {length}"/></geometry></visual>'
            f'<collision><origin xyz="0 0 {length / 2}"/><geometry><box size="0.04 0.04 {length}"/></geometry>'
            f'</collision><inertial><origin xyz="0 0 {length / 2}"/><mass value="0.5"/>'
            '<inertia ixx="0.004" iyy="0.004" izz="0.0002" ixy="0" ixz="0" iyz="0"/></inertial></link>')


TEST_URDF = f"""<?xml version="1.0"?>
<robot name="three_joint_arm">
  <link name="base"/>{_link('l1')}{_link('l2')}{_link('l3', 0.2)}{_link('finger_link', 0.05)}
  <joint name="shoulder" type="continuous"><parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit effort="20" velocity="1.0"/></joint>
  <joint name="elbow" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.3"/>
    <axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="20" velocity="0.5"/></joint>
  <joint name="wrist" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0 0 0.3"/>
    <axis xyz="0 1 0"/><limit lower="-2.0" upper="2.0" effort="10" velocity="0.8"/></joint>
  <joint name="finger" type="revolute"><parent link="l3"/><child link="finger_link"/><origin xyz="0 0 0.2"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="1.2" effort="1" velocity="2"/></joint>
</robot>"""


def test_limits() -> RobotLimits:
    return RobotLimits.from_urdf(parse_urdf(TEST_URDF), ARM, FINGER)


test_limits.__test__ = False  # a factory, not a test


class IntegratingBackend(RobotHW):
    """An ideal arm: position integrates the written velocity; ``fail_reads``/``fail_reconnects`` inject faults."""

    Config = dict

    def init(self, config, time):
        self.writes = []
        self.fail_reads = 0
        self.fail_reconnects = 0
        self.closed = False
        self.state.arm_position = np.array(config.get("start", np.zeros(self.limits.arm.count)), float)

    def read(self, time, period):
        from jaco_hand_teleop.errors import HardwareError
        if self.fail_reads:
            self.fail_reads -= 1
            raise HardwareError("link lost (injected)")
        self.state.stamp = time

    def write(self, time, period):
        self.writes.append((time, self.command.velocity.copy(), self.command.gripper))
        self.state.arm_position = self.state.arm_position + self.command.velocity * period
        self.state.arm_velocity = self.command.velocity.copy()
        self.state.finger_position = self.limits.finger_positions(self.command.gripper)

    def reconnect(self, time):
        from jaco_hand_teleop.errors import HardwareError
        if self.fail_reconnects:
            self.fail_reconnects -= 1
            raise HardwareError("still no link (injected)")

    def close(self):
        self.closed = True
