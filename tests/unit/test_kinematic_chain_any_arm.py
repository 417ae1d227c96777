"""The kinematics module on arms other than the Jaco, and its refusal of unusable descriptions."""
import math
import os
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from jaco_hand_teleop.errors import ModelError
from jaco_hand_teleop.kinematic_chain import KinematicChain
from control_arms import DATA, FAST_ARMS
from kinematics_reference import fd_jacobian


def urdf(joints, name="test_arm"):
    """URDF text of a serial arm: joints = [(type, xyz, rpy, axis, lower, upper)], links l0..lN + a fixed tool."""
    parts = [f'<robot name="{name}">'] + [f'<link name="l{i}"/>' for i in range(len(joints) + 1)]
    parts.append('<link name="tool"/>')
    for i, (kind, xyz, rpy, axis, lower, upper) in enumerate(joints):
        limit = "" if kind == "fixed" else f'<limit lower="{lower}" upper="{upper}" effort="10" velocity="1.5"/>'
        parts.append(f'<joint name="j{i + 1}" type="{kind}"><parent link="l{i}"/><child link="l{i + 1}"/>'
                     f'<origin xyz="{xyz}" rpy="{rpy}"/><axis xyz="{axis}"/>{limit}</joint>')
    parts.append(f'<joint name="tool_joint" type="fixed"><parent link="l{len(joints)}"/><child link="tool"/>'
                 '<origin xyz="0.1 0 0" rpy="0 0 0"/></joint></robot>')
    return "".join(parts)


# A 3-DOF anthropomorphic arm: yaw about z, then two pitch joints about y, links 0.3 and 0.25, tool 0.1 beyond.
ARM3 = urdf([("revolute", "0 0 0.2", "0 0 0", "0 0 1", -3, 3),
             ("revolute", "0 0 0", "0 0 0", "0 1 0", -2, 2),
             ("revolute", "0.3 0 0", "0 0 0", "0 1 0", -2.5, 2.5),
             ("fixed", "0.15 0 0", "0 0 0", "1 0 0", 0, 0)])




def test_three_dof_fk_matches_closed_form():
    chain = KinematicChain.from_urdf_string(ARM3, "l0", "tool")
    assert chain.dof == 3 and chain.joint_names == ("j1", "j2", "j3")
    rng = np.random.default_rng(3)
    for _ in range(100):
        q = rng.uniform(chain.lower, chain.upper)
        # links: 0.3 to the elbow, then 0.15 (fixed joint) + 0.1 (tool) = 0.25 beyond it
        r = 0.3 * math.cos(q[1]) + 0.25 * math.cos(q[1] + q[2])
        z = 0.2 - 0.3 * math.sin(q[1]) - 0.25 * math.sin(q[1] + q[2])
        expected = np.array([r * math.cos(q[0]), r * math.sin(q[0]), z])
        np.testing.assert_allclose(chain.fk(q)[:3, 3], expected, atol=1e-9)


def test_limits_and_types_come_from_the_urdf():
    text = urdf([("continuous", "0 0 0.1", "0 0 0", "0 0 1", 0, 0),
                 ("prismatic", "0 0 0", "0 0 0", "0 0 1", 0.0, 0.4),
                 ("revolute", "0 0 0", "0 0 0", "1 0 0", -1, 1)])
    chain = KinematicChain.from_urdf_string(text, "l0", "tool")
    assert list(chain.continuous) == [True, False, False]
    assert list(chain.prismatic) == [False, True, False]
    assert chain.lower[0] == -math.inf and chain.upper[0] == math.inf
    np.testing.assert_allclose(chain.lower[1:], [0.0, -1])
    np.testing.assert_allclose(chain.upper[1:], [0.4, 1])
    np.testing.assert_allclose(chain.velocity_limits, [1.5] * 3)
    # the prismatic joint moves the tool straight up by q
    np.testing.assert_allclose(chain.fk([0, 0.25, 0])[:3, 3] - chain.fk([0, 0, 0])[:3, 3], [0, 0, 0.25], atol=1e-12)


def seven_dof():
    """A 7-DOF arm with alternating z/y axes and tilted origins (a generic redundant manipulator)."""
    specs = [("revolute", "0 0 0.33", "0 0 0", "0 0 1"), ("revolute", "0 0 0", "-1.5708 0 0", "0 0 1"),
             ("revolute", "0 -0.316 0", "1.5708 0 0", "0 0 1"), ("revolute", "0.0825 0 0", "1.5708 0 0", "0 0 1"),
             ("revolute", "-0.0825 0.384 0", "-1.5708 0 0", "0 0 1"), ("revolute", "0 0 0", "1.5708 0 0", "0 0 1"),
             ("revolute", "0.088 0 0", "1.5708 0 0", "0 0 1")]
    return urdf([(k, x, r, a, -2.8, 2.8) for k, x, r, a in specs], name="arm7")


@pytest.mark.parametrize("text,tip", [(ARM3, "tool"), (seven_dof(), "tool")])
def test_jacobian_matches_finite_differences_on_any_arm(text, tip):
    chain = KinematicChain.from_urdf_string(text, "l0", tip)
    rng = np.random.default_rng(4)
    for _ in range(30):
        q = rng.uniform(chain.lower * 0.9, chain.upper * 0.9)
        assert np.abs(chain.jacobian(q) - fd_jacobian(chain, q)).max() <= 1e-6


def test_seven_dof_chain_has_seven_joints():
    chain = KinematicChain.from_urdf_string(seven_dof(), "l0", "tool")
    assert chain.dof == 7 and chain.jacobian(np.zeros(7)).shape == (6, 7)


def test_sub_chain_between_inner_links():
    chain = KinematicChain.from_urdf_string(seven_dof(), "l2", "l6")
    assert chain.joint_names == ("j3", "j4", "j5", "j6")


def test_too_few_joints_is_refused_with_the_count():
    text = urdf([("revolute", "0 0 0.1", "0 0 0", "0 0 1", -1, 1), ("revolute", "0.2 0 0", "0 0 0", "0 1 0", -1, 1)])
    with pytest.raises(ModelError, match=r"2 movable joint\(s\) \(j1, j2\); at least 3"):
        KinematicChain.from_urdf_string(text, "l0", "tool")


def test_missing_link_lists_the_links():
    with pytest.raises(ModelError, match=r"tip link 'hand' is not in robot 'test_arm'; its links are: l0, l1"):
        KinematicChain.from_urdf_string(ARM3, "l0", "hand")


def test_tip_not_below_base():
    with pytest.raises(ModelError, match="is not below base link"):
        KinematicChain.from_urdf_string(ARM3, "l2", "l1")


@pytest.mark.parametrize("text,message", [
    ("<robot name='x'><link name='a'>", "malformed URDF"),
    ("<model/>", "root element is <model>"),
    ("<robot name='x'><link name='a'/><joint name='j' type='hinge'><parent link='a'/><child link='a'/></joint>"
     "</robot>", "type 'hinge' is not one of revolute"),
    ("<robot name='x'><link name='a'/><link name='b'/><joint name='j' type='revolute'><parent link='a'/>"
     "<child link='b'/></joint></robot>", "needs a <limit"),
    ("<robot name='x'><link name='a'/><joint name='j' type='fixed'><parent link='a'/><child link='c'/></joint>"
     "</robot>", "child link 'c' is not defined; links are: a"),
    ("<robot name='x'><link name='a'/><link name='b'/><joint name='j' type='revolute'><parent link='a'/>"
     "<child link='b'/><origin xyz='0 0 nan'/><limit lower='0' upper='1'/></joint></robot>", "finite numbers"),
])
def test_malformed_urdf_is_refused_with_one_clear_message(text, message):
    with pytest.raises(ModelError, match=message):
        KinematicChain.from_urdf_string(text, "a", "b")


def test_wrong_joint_vector_length_is_refused():
    chain = KinematicChain.from_urdf_string(ARM3, "l0", "tool")
    with pytest.raises(ValueError, match="expected 3 joint values"):
        chain.fk([0, 0])


def test_soft_limits_of_a_safety_controller_narrow_the_joint_range():
    """pybullet_data's Franka Panda gives hard <limit>s and narrower <safety_controller> soft limits: the chain
    keeps the narrower range (read here from the file itself)."""
    root = ET.parse(os.path.join(DATA, "franka_panda", "panda.urdf")).getroot()
    chain = FAST_ARMS["panda"]()
    for i, name in enumerate(chain.joint_names):
        joint = root.find(f"joint[@name='{name}']")
        hard, soft = joint.find("limit"), joint.find("safety_controller")
        assert chain.lower[i] == max(float(hard.get("lower")), float(soft.get("soft_lower_limit")))
        assert chain.upper[i] == min(float(hard.get("upper")), float(soft.get("soft_upper_limit")))
    assert chain.upper[3] < float(root.find("joint[@name='panda_joint4']/limit").get("upper"))   # soft wins here
