"""Parameters of the hw_interface node (``config/hw_interface.yaml``) and how they split into the node's own
settings and the chosen backend's section (pure)."""
from dataclasses import dataclass
from typing import Any, Mapping, Tuple, Type

from jaco_hand_teleop.config_loading import load_config, param
from jaco_hand_teleop.errors import ConfigError
from jaco_hw_interface.backend_registry import backend_class, known_backends
from jaco_hw_interface.jaco_defaults import JACO_ARM_JOINTS, JACO_FINGER_JOINTS, KINOVA_HOME
from jaco_hw_interface.robot_hw import RobotHW


@dataclass(frozen=True)
class HwInterfaceConfig:
    """The node's settings; the backend's own parameters live in a sub-mapping named after its ``type``."""

    type: str = param("pybullet", doc="backend: pybullet (simulation), kinova (the real Jaco over USB) or "
                                      "kinova_ros (through a running kinova-ros driver)")
    rate: float = param(100.0, unit="Hz", low=1.0, high=1000.0, doc="read/write loop rate (the Jaco needs 100)")
    watchdog_timeout: float = param(0.05, unit="s", low=0.0, high=0.5, low_open=True,
                                    doc="a velocity command older than this commands zero")
    acceleration_limit: float = param(15.0, unit="rad/s^2", low=0.5, high=200.0,
                                      doc="of the executed command, every joint; stops decelerate at it")
    absurd_velocity_factor: float = param(1.5, low=1.0, high=100.0,
                                          doc="a velocity command beyond this times a joint's limit is refused")
    urdf_path: str = param("", doc="robot URDF file; empty = the /robot_description parameter")
    arm_joints: tuple = param(JACO_ARM_JOINTS, doc="arm joints, the velocity command's order")
    finger_joints: tuple = param(JACO_FINGER_JOINTS, doc="gripper finger joints (0 open .. upper closed)")
    home: tuple = param(KINOVA_HOME, unit="rad", doc="home position, arm joint order")
    homing_speed_fraction: float = param(0.3, low=0.0, high=1.0, low_open=True,
                                         doc="homing speed as a fraction of each joint's velocity limit")
    reconnect_interval: float = param(1.0, unit="s", low=0.01, high=60.0, doc="between reconnection attempts")
    publish_clock: bool = param(False, doc="publish /clock from the loop (simulated time; set /use_sim_time)")
    real_time_factor: float = param(1.0, low=0.0, high=1000.0, low_open=True,
                                    doc="with publish_clock: simulated seconds per wall second")
    diagnostics_rate: float = param(1.0, unit="Hz", low=0.1, high=100.0, doc="/diagnostics publishing rate")

    def __post_init__(self):
        if len(self.home) != len(self.arm_joints):
            raise ValueError(f"home has {len(self.home)} values but arm_joints names {len(self.arm_joints)} joints")
        if not self.arm_joints:
            raise ValueError("arm_joints: at least one arm joint is needed")


def load_hw_interface_config(params: Mapping[str, Any], section: str) -> Tuple[HwInterfaceConfig, Type[RobotHW], Any]:
    """(node settings, backend class, backend settings) from the node's private parameters ``params``. Sections of
    the backends not chosen are ignored. Raises ConfigError naming the key."""
    if not isinstance(params, Mapping):
        raise ConfigError(f"{section}: expected a mapping of parameters, got {params!r}")
    values = dict(params)
    values.pop("keep_out", None)   # the keep-out zones' group: jaco_hand_teleop.control.keep_out_config
    sections = {name: values.pop(name, None) or {} for name in known_backends()}
    cfg = load_config(HwInterfaceConfig, values, section=section)
    try:
        cls = backend_class(cfg.type)
    except ConfigError as exc:
        raise ConfigError(f"{section}.{exc}") from None
    if cls.required_rate is not None and cfg.rate != cls.required_rate:
        raise ConfigError(f"{section}.rate: the {cfg.type} backend needs exactly {cls.required_rate:g} Hz, "
                          f"got {cfg.rate:g}")
    backend_values = sections[cfg.type]
    if not isinstance(backend_values, Mapping):
        raise ConfigError(f"{section}.{cfg.type}: must be a mapping of the backend's parameters")
    return cfg, cls, load_config(cls.Config, backend_values, section=f"{section}.{cfg.type}")
