"""The simulation backend: any arm's URDF in PyBullet, velocity-controlled under the URDF's effort and velocity
limits, physics stepped at its own fixed rate up to the time each ``read`` is given, on a table with an object to
grasp.

What the simulated arm does stays within the URDF velocity limits whatever pushes it: the velocity motors' target
moves linearly from the previous command to the new one over the period (no step in the target; a zero target
holds the position where the stop ended, as a velocity motor at zero creeps under load), and after every
physics step a joint that moved or moves faster than its limit (driven back by a contact, or by another joint's
reaction torque beyond its motor's effort) is set back to the limit, as a geared actuator that cannot be
back-driven would be. The state of
each ``read`` is interpolated between the two physics steps around its time, so /joint_states positions belong to
their stamps (no 1.25x finite-difference speeds from 2 or 3 steps per 10 ms)."""
import math
import os
import tempfile
from dataclasses import dataclass
from typing import Dict, List

import numpy as np

from jaco_hand_teleop.config_loading import param
from jaco_hand_teleop.errors import ConfigError, HardwareError
from jaco_hw_interface.backend_registry import register_backend
from jaco_hw_interface.jaco_defaults import KINOVA_HOME
from jaco_hw_interface.pybullet_scene import SceneBodies, build_scene
from jaco_hw_interface.robot_hw import RobotHW, SceneObject

HOLD_GAIN = 0.1  # [-] PyBullet's position motor holding a stopped arm: share of the position error corrected per step
MAX_CATCH_UP = 0.25  # [s] of physics stepped at most per read, so a stalled loop does not freeze in catch-up


@dataclass(frozen=True)
class PyBulletConfig:
    gui: bool = param(False, doc="open PyBullet's window (needs a display)")
    physics_rate: float = param(240.0, unit="Hz", low=50.0, high=10000.0, doc="fixed physics step rate")
    gravity: float = param(9.81, unit="m/s^2", low=0.0, high=20.0)
    initial_position: tuple = param(KINOVA_HOME, unit="rad", doc="arm joints at start, arm order")
    default_effort: float = param(30.0, unit="N m", low=0.0, low_open=True,
                                  doc="motor effort for joints whose URDF gives none")
    table: bool = param(True, doc="add the table and the graspable object")
    table_center: tuple = param((0.1, -0.3), unit="m", length=2, doc="table centre (x, y) in the base frame")
    table_size: tuple = param((1.0, 1.0, 0.04), unit="m", length=3, low=0.01, doc="table (x, y, thickness)")
    table_top: float = param(0.0, unit="m", low=-2.0, high=2.0, doc="table top height in the base frame")
    object_position: tuple = param((0.25, -0.45), unit="m", length=2, doc="graspable cube (x, y) on the table")
    object_size: float = param(0.05, unit="m", low=0.01, high=0.2, doc="cube edge")
    object_mass: float = param(0.05, unit="kg", low=0.001, high=2.0)
    friction: float = param(2.5, low=0.0, high=10.0, doc="lateral friction of the finger pads, cube and table")


@register_backend("pybullet")
class PyBulletBackend(RobotHW):
    """Simulated arm. ``read(time)`` advances physics to ``time`` [s] (from the time given to ``init``), so
    the simulation follows whatever clock the loop uses, wall or simulated."""

    Config = PyBulletConfig

    def init(self, config: PyBulletConfig, time: float) -> None:
        import pybullet
        from pybullet_utils.bullet_client import BulletClient
        self.config = config
        self._pybullet_error = pybullet.error
        if config.gui and not os.environ.get("DISPLAY"):  # PyBullet's GUI would exit the process
            raise ConfigError("pybullet.gui: true but there is no display: set pybullet/gui false or DISPLAY")
        start = config.initial_position
        if len(start) != self.limits.arm.count:
            raise ConfigError(f"pybullet.initial_position has {len(start)} values, the arm has "
                              f"{self.limits.arm.count} joints")
        outside = self.limits.arm.outside(start)
        if outside:
            raise ConfigError(f"pybullet.initial_position: {outside} (the URDF's limits)")
        try:
            self.client = BulletClient(connection_mode=pybullet.GUI if config.gui else pybullet.DIRECT)
        except Exception as exc:  # pybullet raises bare errors (e.g. no display for the GUI)
            raise HardwareError(f"PyBullet cannot start ({exc}); use gui: false without a display") from None
        self.client.setGravity(0, 0, -config.gravity)
        self.dt = 1.0 / config.physics_rate
        self.client.setTimeStep(self.dt)
        with tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False) as stream:
            stream.write(self.urdf_text)
        try:
            self.robot = self.client.loadURDF(stream.name, useFixedBase=True,
                                              flags=pybullet.URDF_USE_INERTIA_FROM_FILE)
        except Exception as exc:
            raise HardwareError(f"PyBullet cannot load the URDF: {exc}") from None
        finally:
            os.unlink(stream.name)
        self._lighten_massless_links()
        index = {self.client.getJointInfo(self.robot, i)[1].decode(): i
                 for i in range(self.client.getNumJoints(self.robot))}
        self.arm_ids = [index[name] for name in self.limits.arm.names]
        self.finger_ids = [index[name] for name in self.limits.fingers.names]
        self._joint_ids = self.arm_ids + self.finger_ids
        self.arm_effort = self._efforts(self.limits.arm.effort)
        self.finger_effort = self._efforts(self.limits.fingers.effort)
        for joint, q in zip(self.arm_ids, start):
            self.client.resetJointState(self.robot, joint, float(q))
        for joint, q in zip(self.finger_ids, self.limits.fingers.lower):
            self.client.resetJointState(self.robot, joint, float(q))
        for link in self.finger_ids:
            self.client.changeDynamics(self.robot, link, lateralFriction=config.friction)
        self.scene = self._scene() if config.table else None
        self.sim_time = float(time)  # [s] physics time: read(time) steps it to time (or one step past it)
        self.steps = 0
        self.clamps = 0  # physics steps in which a joint was slowed to its velocity limit
        self._target = np.zeros(self.limits.arm.count)       # [rad/s] motor target at the end of the ramp
        self._ramp_start = np.zeros(self.limits.arm.count)   # [rad/s] motor target at the start of the ramp
        self._ramp = (0.0, 0.0)                              # [s] (start, duration) of the ramp in physics time
        self._before, self._after = None, self._joint_states()  # joint states one step before / at sim_time
        self._hold = None  # [rad] where the arm is held while its target velocity is zero
        self._speed_limit = self.limits.arm.velocity               # [rad/s] held after every physics step
        self._step_limit = self.limits.arm.velocity * self.dt      # [rad] the most a joint moves in one step
        self.write(time, 0.0)  # hold still until the first real command
        self.read(time, 0.0)

    def _lighten_massless_links(self) -> None:
        """PyBullet gives a link without <inertial> (frames like the end effector) 1 kg and 1 kg m^2, which makes
        the wrist sluggish; give such links a negligible mass instead."""
        for link in range(self.client.getNumJoints(self.robot)):
            mass, _, inertia = self.client.getDynamicsInfo(self.robot, link)[:3]
            if mass == 1.0 and tuple(inertia) == (1.0, 1.0, 1.0):
                self.client.changeDynamics(self.robot, link, mass=1e-4, localInertiaDiagonal=[1e-9] * 3)

    def _efforts(self, efforts: np.ndarray) -> List[float]:
        return [float(e) if math.isfinite(e) else self.config.default_effort for e in efforts]

    def _scene(self) -> SceneBodies:
        c = self.config
        scene = build_scene(self.client, c.table_center, c.table_size, c.table_top, c.object_position,
                            c.object_size, c.object_mass, c.friction)
        for link in range(-1, self.arm_ids[0] + 1):  # the base and the first moving link stand on the table
            self.client.setCollisionFilterPair(scene.table, self.robot, -1, link, 0)
        return scene

    def read(self, time: float, period: float) -> None:
        try:
            self._step_and_read(time)
        except self._pybullet_error as exc:  # e.g. the GUI window was closed
            raise HardwareError(f"PyBullet: {exc}") from None

    def _joint_states(self) -> np.ndarray:
        """(position, velocity, effort) x (arm joints then fingers) of the current physics step."""
        states = self.client.getJointStates(self.robot, self._joint_ids)
        return np.array([(j[0], j[1], j[3]) for j in states]).T

    def _step(self) -> None:
        """One physics step with the motor target on its ramp, then the velocity limits held. (Plain float and
        np.minimum/np.maximum arithmetic: this runs at the physics rate, and np.clip costs ~10 us a call.)"""
        start, duration = self._ramp
        progress = 1.0 if duration <= 0 else min(max((self.sim_time + self.dt - start) / duration, 0.0), 1.0)
        target = self._ramp_start + (self._target - self._ramp_start) * progress
        arm = len(self.arm_ids)
        client = self.client
        if target.any():
            self._hold = None
            client.setJointMotorControlArray(self.robot, self.arm_ids, client.VELOCITY_CONTROL,
                                             targetVelocities=target.tolist(), forces=self.arm_effort)
        else:  # stopped: hold where the stop ended (a velocity motor at zero creeps under load)
            if self._hold is None:
                self._hold = self._after[0, :arm].tolist()
            client.setJointMotorControlArray(self.robot, self.arm_ids, client.POSITION_CONTROL,
                                             targetPositions=self._hold, targetVelocities=[0.0] * arm,
                                             forces=self.arm_effort, positionGains=[HOLD_GAIN] * arm,
                                             velocityGains=[1.0] * arm)
        client.stepSimulation()
        self.sim_time += self.dt
        self.steps += 1
        states = self._joint_states()
        measured_position, measured_velocity = states[0, :arm], states[1, :arm]
        step = self._step_limit
        previous = self._after[0, :arm]
        # a contact's penetration recovery moves positions without a velocity: bound the step's motion too
        position = np.minimum(np.maximum(measured_position, previous - step), previous + step)
        velocity = np.minimum(np.maximum(measured_velocity, -self._speed_limit), self._speed_limit)
        fast = (position != measured_position) | (velocity != measured_velocity)
        if fast.any():
            self.clamps += 1
            for i in np.flatnonzero(fast):
                client.resetJointState(self.robot, self.arm_ids[i], float(position[i]), float(velocity[i]))
            states[0, :arm], states[1, :arm] = position, velocity
        self._before, self._after = self._after, states

    def _step_and_read(self, time: float) -> None:
        time = float(time)
        if time - self.sim_time > MAX_CATCH_UP:  # a stalled loop: skip ahead instead of freezing in catch-up
            self.sim_time = time - MAX_CATCH_UP
        while self.sim_time < time - 1e-9:  # until the physics is at or just past ``time``
            self._step()
        if self._before is None or time >= self.sim_time:
            now = self._after
        else:  # interpolated between the step before and the step at sim_time
            w = np.clip((time - (self.sim_time - self.dt)) / self.dt, 0.0, 1.0)
            now = self._before + w * (self._after - self._before)
        arm = len(self.arm_ids)
        s = self.state
        s.arm_position, s.arm_velocity, s.arm_effort = now[0, :arm], now[1, :arm], now[2, :arm]
        s.finger_position, s.finger_velocity, s.finger_effort = now[0, arm:], now[1, arm:], now[2, arm:]
        s.stamp = time

    def write(self, time: float, period: float) -> None:
        try:
            self._send_motor_commands(time, period)
        except self._pybullet_error as exc:
            raise HardwareError(f"PyBullet: {exc}") from None

    def _send_motor_commands(self, time: float, period: float) -> None:
        """The arm's motor target ramps from where it is to the command between ``time`` and the next write,
        ``period`` [s] later (0: at once), so consecutive commands give a target without steps."""
        start, duration = self._ramp
        progress = 1.0 if duration <= 0 else float(np.clip((self.sim_time - start) / duration, 0.0, 1.0))
        self._ramp_start = self._ramp_start + (self._target - self._ramp_start) * progress
        self._target = np.array(self.command.velocity, float)
        self._ramp = (float(time), float(period))  # applied by each physics step
        targets = self.limits.finger_positions(self.command.gripper)
        for joint, target, effort, speed in zip(self.finger_ids, targets, self.finger_effort,
                                                self.limits.fingers.velocity):
            self.client.setJointMotorControl2(self.robot, joint, self.client.POSITION_CONTROL,
                                              targetPosition=float(target), force=effort,
                                              maxVelocity=float(speed) if math.isfinite(speed) else 10.0)

    def object_position(self) -> np.ndarray:
        """The graspable cube's centre [m] in the base frame (for tests and the demo)."""
        return np.array(self.client.getBasePositionAndOrientation(self.scene.graspable)[0])

    def scene_objects(self) -> Dict[str, SceneObject]:
        return {"cube": SceneObject(self.object_position(), self.config.object_size)} if self.config.table else {}

    def close(self) -> None:
        self.client.disconnect()

    def diagnostics(self) -> Dict[str, str]:
        return {"physics rate [Hz]": f"{self.config.physics_rate:g}", "physics steps": str(self.steps),
                "physics time [s]": f"{(self.sim_time or 0.0):.3f}", "velocity clamps": str(self.clamps)}
