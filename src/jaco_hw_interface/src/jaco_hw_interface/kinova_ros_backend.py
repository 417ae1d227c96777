"""An arm driven through a running kinova-ros driver (Kinova's ROS package) instead of the SDK: one
kinova_msgs/JointVelocity [deg/s] per 10 ms cycle on ``/<prefix>_driver/in/joint_velocity``; positions from its
``out/joint_state`` (10 Hz), unwrapped and advanced by the 10 ms velocity points sent since each sample (so /joint_states keep
the loop's rate); a state older than ``state_timeout`` is a link fault (no /joint_states until it is fresh again);
the gripper through its ``fingers_action/finger_positions`` action; ``in/home_arm`` at start on request."""
import time as wall_time
from dataclasses import dataclass
from typing import Callable, Dict, Optional

import numpy as np

from jaco_hand_teleop.config_loading import param
from jaco_hand_teleop.errors import HardwareError
from jaco_hw_interface.angle_unwrapping import AngleUnwrapper
from jaco_hw_interface.backend_registry import register_backend
from jaco_hw_interface.kinova_ros_state import (MAX_ACTUATORS, DeadReckoning, DriverSample, FingerGoalPolicy,
                                                driver_joint_names, joint_velocity_fields)
from jaco_hw_interface.robot_hw import RobotHW
from jaco_hw_interface.robot_limits import RobotLimits

POLL_INTERVAL = 0.02  # [s] while waiting for the driver's joint states at start
REST_TOLERANCE = 1e-3  # [rad] between two driver states: the arm has come to rest after in/home_arm


@dataclass(frozen=True)
class KinovaRosConfig:
    prefix: str = param("j2n6s300", doc="kinova-ros robot name: node /<prefix>_driver, joints <prefix>_joint_<i>")
    state_timeout: float = param(0.25, unit="s", low=0.05, high=2.0,
                                 doc="a driver joint state older than this is a link fault (it publishes every 0.1 s)")
    start_timeout: float = param(5.0, unit="s", low=0.0, high=120.0, doc="wait this long for its first joint state")
    home_on_start: bool = param(False, doc="call in/home_arm at start: the arm moves to Kinova's home and the driver "
                                           "initialises the fingers (they open and close)")
    home_timeout: float = param(30.0, unit="s", low=0.1, high=120.0,
                                doc="longest wait for in/home_arm to appear, and for the arm to rest after it")
    finger_closed_angle: float = param(1.3963, unit="rad", low=0.01, high=10.0,
                                       doc="the driver's finger joint angle when closed (6800 ticks x 80/6800 deg)")
    finger_closed_ticks: float = param(6800.0, unit="ticks", low=1.0, high=20000.0,
                                       doc="finger goal for closed: ~6800 (Jaco2), ~5400 (Jaco v1)")
    finger_goal_step: float = param(0.05, low=0.0, high=1.0, low_open=True,
                                    doc="smallest gripper change [closure 0..1] that sends a finger goal")
    finger_goal_interval: float = param(1.0, unit="s", low=0.0, high=60.0,
                                        doc="between finger goals (a goal holds the arm while the fingers move)")


@register_backend("kinova_ros")
class KinovaRosBackend(RobotHW):
    """Any arm of a kinova-ros driver (up to 7 actuators, 2 or 3 fingers). The loop must run at exactly 100 Hz.
    ``link_factory(prefix, arm_names, finger_names)`` makes the connection to the driver (default: the rospy
    :class:`~jaco_hw_interface.ros_kinova_driver.KinovaRosDriverLink`, imported only then, so that this module
    stays pure); ``sleep`` and ``clock`` [s] pace the waits at start."""

    Config = KinovaRosConfig
    required_rate = 100.0  # [Hz] kinova-ros turns each JointVelocity into one 10 ms point of the arm's stream

    def __init__(self, limits: RobotLimits, urdf_text: str, link_factory: Optional[Callable] = None,
                 sleep: Callable[[float], None] = wall_time.sleep, clock: Callable[[], float] = wall_time.monotonic):
        super().__init__(limits, urdf_text)
        self.link_factory, self.sleep, self.clock = link_factory, sleep, clock
        self.link = None
        self.samples = 0  # driver joint states used
        self.finger_goals: Optional[FingerGoalPolicy] = None

    def init(self, config: KinovaRosConfig, time: float) -> None:
        if self.limits.arm.count > MAX_ACTUATORS:
            raise HardwareError(f"kinova-ros drives at most {MAX_ACTUATORS} actuators, the arm has "
                                f"{self.limits.arm.count}")
        if self.limits.fingers.count > 3:
            raise HardwareError(f"kinova-ros drives at most 3 fingers, the gripper has {self.limits.fingers.count}")
        self.config = config
        factory = self.link_factory
        if factory is None:
            from jaco_hw_interface.ros_kinova_driver import KinovaRosDriverLink  # rospy: only inside the node
            factory = KinovaRosDriverLink
        self.link = factory(config.prefix, *driver_joint_names(config.prefix, self.limits.arm.count,
                                                               self.limits.fingers.count))
        self._wait_for_state(config.start_timeout, "at start")
        if config.home_on_start:
            self.link.home(config.home_timeout)
            self._wait_for_rest(config.home_timeout)
        self._restart()
        self.read(time, 0.0)
        self.finger_goals = FingerGoalPolicy(config.finger_goal_step, config.finger_goal_interval,
                                        self.limits.closure(self.state.finger_position))

    def _wait_for_state(self, timeout: float, when: str, newer_than: float = -np.inf) -> None:
        start = self.clock()
        while True:
            sample = self.link.latest()
            if sample is not None and sample.arrival > newer_than:
                return
            if self.clock() - start >= timeout:
                bad = f" (received but unusable: {self.link.bad_state})" if self.link.bad_state else ""
                raise HardwareError(f"no joint state on {self.link.state_topic} {when} within {timeout:g} s{bad}; is "
                                    f"the kinova-ros driver running (roslaunch kinova_bringup kinova_robot.launch "
                                    f"kinova_robotType:={self.config.prefix})?")
            self.sleep(POLL_INTERVAL)

    def _wait_for_rest(self, timeout: float) -> None:
        """Until two successive driver states differ by less than REST_TOLERANCE (in/home_arm may return while
        the arm still moves: the driver's MoveHome, then InitFingers)."""
        start, previous = self.clock(), self.link.latest()
        while True:
            self.sleep(POLL_INTERVAL)
            sample = self.link.latest()
            if sample is not previous:
                step = np.abs(np.angle(np.exp(1j * (np.asarray(sample.arm) - previous.arm))))
                if np.all(step < REST_TOLERANCE) and sample.arrival - previous.arrival <= self.config.state_timeout:
                    return
                previous = sample
            if self.clock() - start >= timeout:
                raise HardwareError(f"the arm has not come to rest within {timeout:g} s after "
                                    f"{self.link.home_service} (~kinova_ros/home_timeout)")

    def _restart(self) -> None:
        """Forget the previous samples: the next one is mapped afresh into the URDF's ranges."""
        self.unwrapper = AngleUnwrapper(self.limits.arm.lower, self.limits.arm.upper)
        self.reckoning = DeadReckoning(self.config.state_timeout, 1.0 / self.required_rate)
        self._sample = None

    def _fresh_sample(self, time: float) -> DriverSample:
        sample = self.link.latest()
        age = time - sample.arrival if sample is not None else np.inf
        if age > self.config.state_timeout:
            raise HardwareError(f"no joint state from the kinova-ros driver on {self.link.state_topic} for "
                                f"{age:.2f} s (state_timeout {self.config.state_timeout:g} s)")
        return sample

    def read(self, time: float, period: float) -> None:
        sample = self._fresh_sample(time)
        if sample is not self._sample:
            self._sample = sample
            self.samples += 1
            measured = sample.measured_at(self.config.state_timeout)
            self.reckoning.measured(measured, self.unwrapper.update(sample.arm))
        s, f = self.state, self.limits.fingers
        s.arm_position = self.reckoning.estimate(time)
        s.arm_velocity = self.reckoning.velocity(time)
        s.arm_effort = np.array(sample.effort, float)
        closure = np.clip(sample.fingers / self.config.finger_closed_angle, 0.0, 1.0)
        s.finger_position = f.lower + closure * (f.upper - f.lower)
        s.finger_velocity = np.zeros(f.count)
        s.finger_effort = np.zeros(f.count)
        s.stamp = float(time)

    def write(self, time: float, period: float) -> None:
        """The arm's velocity [deg/s]; a finger goal [ticks] when the gripper command has moved enough."""
        self.link.send_velocity(joint_velocity_fields(self.command.velocity))
        self.reckoning.sent(time, self.command.velocity)
        closure = float(np.clip(self.command.gripper, 0.0, 1.0))
        if self.limits.fingers.count and self.finger_goals.due(closure, time):
            self.link.send_fingers([closure * self.config.finger_closed_ticks] * self.limits.fingers.count,
                                   goal_id=f"jaco_hw_interface-{self.finger_goals.goals}-{time:.3f}")

    def reconnect(self, time: float) -> None:
        """Succeeds once the driver's joint states are fresh again; the arm was stopped by the loop."""
        self._fresh_sample(time)
        self._restart()
        self.read(time, 0.0)

    def close(self) -> None:
        if self.link is not None:
            self.link.close()

    def diagnostics(self) -> Dict[str, str]:
        sample = self.link.latest() if self.link is not None else None
        return {"driver": f"/{self.config.prefix}_driver", "driver joint states": str(self.samples),
                "driver state stamp [s]": f"{sample.arrival:.3f}" if sample else "none",
                "finger goals sent": str(self.finger_goals.goals if self.finger_goals else 0)}
