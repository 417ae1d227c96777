"""The PyBullet backend: commanded joint velocities give the expected motion, physics steps at its own rate, the
watchdog stops the simulated arm, and the closed gripper holds the cube while the arm lifts it."""
import numpy as np
import pytest

from hw_support import TEST_URDF, test_limits
from jaco_description.model_paths import BASE_LINK, TIP_LINK, urdf_path
from jaco_hand_teleop.config_loading import load_config
from jaco_hand_teleop.kinematic_chain import KinematicChain
from jaco_hand_teleop.urdf_model import load_urdf_file
from jaco_hw_interface.angle_unwrapping import AngleUnwrapper
from jaco_hw_interface.hardware_loop import HardwareLoop
from jaco_hw_interface.jaco_defaults import JACO_ARM_JOINTS, JACO_FINGER_JOINTS, KINOVA_HOME
from jaco_hw_interface.pybullet_backend import PyBulletBackend, PyBulletConfig
from jaco_hw_interface.robot_limits import RobotLimits

PERIOD = 0.01


def _test_arm(**config):
    backend = PyBulletBackend(test_limits(), TEST_URDF)
    backend.init(load_config(PyBulletConfig, dict(dict(table=False, initial_position=[0.0, 0.3, -0.3]), **config)),
                 0.0)
    return HardwareLoop(backend, watchdog_timeout=0.05, home=(0, 0, 0), homing_speed_fraction=0.5,
                        reconnect_interval=1.0), backend


def _run(loop, t, seconds, velocity=None, period=PERIOD):
    for _ in range(int(round(seconds / period))):
        t = round(t + period, 9)
        if velocity is not None:
            loop.command_velocity(velocity, t)
        loop.update(t, period)
    return t


def test_commanded_velocity_gives_the_integrated_motion():
    loop, backend = _test_arm()
    q0 = backend.state.arm_position.copy()
    velocity = np.array([0.3, -0.2, 0.4])
    _run(loop, 0.0, 1.0, velocity)
    # the first period is spent accelerating from rest; after that the motors track: dq = v * (T - one period)
    assert backend.state.arm_position - q0 == pytest.approx(velocity * (1.0 - PERIOD), abs=0.01)
    assert backend.state.arm_velocity == pytest.approx(velocity, abs=1e-3)


def test_velocity_beyond_the_urdf_limit_is_capped():
    loop, backend = _test_arm()
    _run(loop, 0.0, 0.3, [1.4, 0.0, 0.0])  # 1.4 x the limit: scaled, not refused
    assert backend.state.arm_velocity[0] == pytest.approx(1.0, abs=1e-3)


@pytest.mark.parametrize("period", [0.01, 0.025])
def test_physics_steps_at_its_own_rate_whatever_the_control_rate(period):
    loop, backend = _test_arm(physics_rate=400.0)
    _run(loop, 0.0, 1.0, [0.1, 0, 0], period=period)
    assert backend.steps == 400


def test_arm_is_at_rest_within_the_watchdog_timeout_plus_the_ramp_down_plus_one_period():
    loop, backend = _test_arm()
    t = _run(loop, 0.0, 0.5, [0.5, 0.0, 0.0])
    last_command = t
    speeds = []
    for _ in range(15):
        t = round(t + PERIOD, 9)
        loop.update(t, PERIOD)
        speeds.append((t - last_command, abs(backend.state.arm_velocity[0])))
    ramp = 0.5 / loop.safety.acceleration_limit  # [s] from 0.5 rad/s to rest at the acceleration limit
    assert all(v > 0.4 for dt, v in speeds if dt < 0.05 - 1e-9)
    assert all(v < 1e-3 for dt, v in speeds if dt >= 0.05 + ramp + PERIOD - 1e-9)


def _ik_down(chain, position, q):
    """Damped least squares to the tool at ``position`` pointing straight down (an independent solver here)."""
    target = np.diag([1.0, -1.0, -1.0])
    for _ in range(300):
        pose = chain.fk(q)
        error = np.r_[position - pose[:3, 3], 0.5 * sum(np.cross(pose[:3, i], target[:, i]) for i in range(3))]
        jac = chain.jacobian(q)
        q = q + jac.T @ np.linalg.solve(jac @ jac.T + 1e-4 * np.eye(6), error)
    return AngleUnwrapper(chain.lower, chain.upper).update(q), float(np.linalg.norm(error))


def test_closed_gripper_holds_the_cube_while_the_arm_lifts_it():
    path = urdf_path()
    chain = KinematicChain.from_urdf_file(path, BASE_LINK, TIP_LINK)
    cube = (0.25, -0.45)
    q, error = _ik_down(chain, np.array([cube[0], cube[1], 0.0]), np.array(KINOVA_HOME))
    assert error < 1e-6 and np.all((q >= chain.lower) & (q <= chain.upper))
    limits = RobotLimits.from_urdf(load_urdf_file(path), JACO_ARM_JOINTS, JACO_FINGER_JOINTS)
    backend = PyBulletBackend(limits, open(path, encoding="utf-8").read())
    backend.init(load_config(PyBulletConfig, dict(initial_position=[float(v) for v in q], object_position=cube)), 0.0)
    loop = HardwareLoop(backend, 0.05, KINOVA_HOME, 0.3, 1.0)
    start = backend.object_position()
    t = 0.0
    for _ in range(100):  # close for 1 s, arm still
        t = round(t + PERIOD, 9)
        loop.command_gripper(1.0)
        loop.command_velocity(np.zeros(6), t)
        loop.update(t, PERIOD)
    assert np.all(backend.state.finger_position < 0.9 * limits.fingers.upper)  # blocked by the cube: contact
    for _ in range(150):  # lift the tool straight up at 0.1 m/s for 1.5 s
        t = round(t + PERIOD, 9)
        v = np.linalg.pinv(chain.jacobian(backend.state.arm_position)) @ np.array([0, 0, 0.1, 0, 0, 0])
        loop.command_velocity(v, t)
        loop.update(t, PERIOD)
    lifted = backend.object_position() - start
    tool_rise = chain.fk(backend.state.arm_position)[2, 3]  # it started at height 0
    assert tool_rise == pytest.approx(0.15, abs=0.02)
    assert lifted[2] == pytest.approx(tool_rise, abs=0.03)


def test_lost_physics_server_is_a_fault_not_a_crash():
    loop, backend = _test_arm()
    _run(loop, 0.0, 0.1, [0.1, 0.0, 0.0])
    backend.client.disconnect()  # as when the GUI window is closed
    result = loop.update(0.11, PERIOD)
    assert result.mode.value == "fault" and result.fault.startswith("PyBullet:")
