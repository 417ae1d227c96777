"""The real Jaco through Kinova's USB SDK: the start sequence of Kinova's own driver, then one ANGULAR_VELOCITY
point [deg/s] per 10 ms cycle, angles read back in degrees and unwrapped, fingers 0..finger_closed ticks."""
from dataclasses import dataclass
from typing import Dict

import numpy as np

from jaco_hand_teleop.config_loading import param
from jaco_hand_teleop.errors import HardwareError
from jaco_hw_interface.angle_unwrapping import AngleUnwrapper
from jaco_hw_interface.backend_registry import register_backend
from jaco_hw_interface.kinova_sdk import (ANGULAR_VELOCITY, ERROR_NO_DEVICE_FOUND, POSITION_MODE, AngularPosition,
                                          KinovaError, KinovaSdk, TrajectoryPoint, error_name)
from jaco_hw_interface.robot_hw import RobotHW
from jaco_hw_interface.usb_discovery import require_kinova_device

ACTUATORS = 7  # slots in the SDK's AngularInfo


@dataclass(frozen=True)
class KinovaConfig:
    sdk_path: str = param("/opt/kinova/API/USBCommandLayerUbuntu.so", doc="Kinova's USBCommandLayerUbuntu.so")
    serial: str = param("", doc="serial number of the arm to use; empty = the first one found")
    check_usb: bool = param(True, doc="look for vendor 0x22CD with pyusb first, for a clear message")
    finger_closed: float = param(6800.0, unit="ticks", low=1.0, high=20000.0,
                                 doc="finger reading when closed: about 6800 (Jaco2), 5400 (Jaco v1)")
    start_attempts: int = param(5, low=1, high=50, doc="GetDevices attempts at start (the SDK's intermittent 1015)")
    init_fingers: bool = param(True, doc="run InitFingers at start (moves the fingers once)")


@register_backend("kinova")
class KinovaBackend(RobotHW):
    """Kinova Jaco (any arm of Kinova's USB SDK with up to 7 actuators). The loop must run at exactly 100 Hz."""

    Config = KinovaConfig
    required_rate = 100.0  # [Hz] slower and the arm never reaches the speed; faster fills its 2000-point FIFO

    def init(self, config: KinovaConfig, time: float) -> None:
        if self.limits.arm.count > ACTUATORS:
            raise HardwareError(f"the Kinova SDK drives at most {ACTUATORS} actuators, the arm has {self.limits.arm.count}")
        self.config = config
        self.usb = require_kinova_device() if config.check_usb else []
        self.sdk = KinovaSdk(config.sdk_path)
        self.unwrapper = AngleUnwrapper(self.limits.arm.lower, self.limits.arm.upper)
        self.points_sent = 0
        self._connect(fingers=config.init_fingers)
        self.read(time, 0.0)

    def _connect(self, fingers: bool) -> None:
        """InitAPI -> GetDevices -> SetActiveDevice -> StartControlAPI -> SetAngularControl (-> InitFingers)."""
        self.sdk.call("InitAPI")
        device = self._find_device()
        self.sdk.call("SetActiveDevice", device)
        self.sdk.call("StartControlAPI")
        self.sdk.call("SetAngularControl")
        if fingers:
            self.sdk.call("InitFingers")
        self.serial = device.SerialNumber.decode(errors="replace")

    def _find_device(self):
        devices, last_error = [], ERROR_NO_DEVICE_FOUND
        for attempt in range(self.config.start_attempts):
            if attempt:
                self.sdk.call("RefresDevicesList")
            try:
                devices = self.sdk.devices()
            except KinovaError as exc:
                last_error = exc.code
                continue
            if devices:
                break
        if not devices:
            if self.usb:
                raise HardwareError(f"USB busy: another program holds the arm (USB lists it at {', '.join(self.usb)} "
                                    f"but the SDK reports {error_name(last_error)} after "
                                    f"{self.config.start_attempts} attempts)")
            raise HardwareError(f"no Jaco found by the Kinova SDK: {error_name(last_error)} after "
                                f"{self.config.start_attempts} attempts; check power and cable")
        serials = [d.SerialNumber.decode(errors="replace") for d in devices]
        if not self.config.serial:
            return devices[0]
        if self.config.serial not in serials:
            raise HardwareError(f"serial: no arm {self.config.serial!r}; connected arms are: " + ", ".join(serials))
        return devices[serials.index(self.config.serial)]

    def _actuators(self, name: str) -> np.ndarray:
        info = self.sdk.read(name, AngularPosition)
        return np.array([getattr(info.Actuators, f"Actuator{i + 1}") for i in range(self.limits.arm.count)], float), \
            info.Fingers

    def read(self, time: float, period: float) -> None:
        degrees, fingers = self._actuators("GetAngularPosition")
        velocity, _ = self._actuators("GetAngularVelocity")
        force, _ = self._actuators("GetAngularForce")
        s = self.state
        s.arm_position = self.unwrapper.update(np.radians(degrees))
        s.arm_velocity = np.radians(velocity)
        s.arm_effort = force  # [N m]
        ticks = np.array([fingers.Finger1, fingers.Finger2, fingers.Finger3][:self.limits.fingers.count], float)
        f = self.limits.fingers
        s.finger_position = f.lower + np.clip(ticks / self.config.finger_closed, 0.0, 1.0) * (f.upper - f.lower)
        s.finger_velocity = np.zeros(f.count)
        s.finger_effort = np.zeros(f.count)
        s.stamp = float(time)

    def write(self, time: float, period: float) -> None:
        point = TrajectoryPoint()
        point.Position.Type = ANGULAR_VELOCITY
        for i, v in enumerate(np.degrees(self.command.velocity)):
            setattr(point.Position.Actuators, f"Actuator{i + 1}", float(v))
        point.Position.HandMode = POSITION_MODE
        ticks = float(np.clip(self.command.gripper, 0.0, 1.0)) * self.config.finger_closed
        point.Position.Fingers.Finger1 = point.Position.Fingers.Finger2 = point.Position.Fingers.Finger3 = ticks
        self.sdk.call("SendAdvanceTrajectory", point)
        self.points_sent += 1

    def reconnect(self, time: float) -> None:
        """CloseAPI, then the start sequence without InitFingers, then drop any queued points: the arm does not
        move until the next command."""
        try:
            self.sdk.call("CloseAPI")
        except KinovaError:
            pass  # the old session is gone anyway
        self._connect(fingers=False)
        self.sdk.call("EraseAllTrajectories")
        self.read(time, 0.0)

    def close(self) -> None:
        for name in ("EraseAllTrajectories", "StopControlAPI", "CloseAPI"):
            try:
                self.sdk.call(name)
            except KinovaError:
                pass  # closing anyway

    def diagnostics(self) -> Dict[str, str]:
        return {"serial": getattr(self, "serial", ""), "points sent": str(self.points_sent),
                "sdk": self.config.sdk_path}
