"""The real Jaco through Kinova's USB SDK: the start sequence of Kinova's own driver (InitAPI and GetDevices retried
at a steady pace, the arm's ready state checked), then one ANGULAR_VELOCITY point [deg/s] per 10 ms cycle carrying
the finger velocities [ticks/s] that servo the fingers to the gripper command; angles read back in degrees and
unwrapped, velocities at the true scale (the SDK reports half), fingers 0..finger_closed ticks."""
import time as wall_time
from dataclasses import dataclass
from typing import Callable, Dict

import numpy as np

from jaco_hand_teleop.config_loading import param
from jaco_hand_teleop.errors import HardwareError
from jaco_hw_interface.angle_unwrapping import AngleUnwrapper
from jaco_hw_interface.backend_registry import register_backend
from jaco_hw_interface.kinova_sdk import (ANGULAR_VELOCITY, ERROR_NO_DEVICE_FOUND, READY_RETRACT_TYPES,
                                          REPORTED_VELOCITY_SCALE, VELOCITY_MODE, AngularPosition, KinovaError,
                                          KinovaSdk, QuickStatus, TrajectoryPoint, error_name, retract_type_name)
from jaco_hw_interface.robot_hw import RobotHW
from jaco_hw_interface.robot_limits import RobotLimits
from jaco_hw_interface.usb_discovery import require_kinova_device

ACTUATORS = 7  # slots in the SDK's AngularInfo
FINGER_GAIN = 10.0  # [1/s] finger velocity per tick of position error: the fingers slow over their last 10th second


@dataclass(frozen=True)
class KinovaConfig:
    sdk_path: str = param("/opt/kinova/API/USBCommandLayerUbuntu.so", doc="Kinova's USBCommandLayerUbuntu.so")
    serial: str = param("", doc="serial number of the arm to use; empty = the first one found")
    check_usb: bool = param(True, doc="look for vendor 0x22CD with pyusb first, for a clear message")
    finger_closed: float = param(6800.0, unit="ticks", low=1.0, high=20000.0,
                                 doc="finger reading when closed: about 6800 (Jaco2), 5400 (Jaco v1)")
    finger_speed: float = param(3000.0, unit="ticks/s", low=1.0, high=10000.0,
                                doc="fastest finger velocity sent (the fingers cross 0..finger_closed in ~2 s)")
    start_timeout: float = param(5.0, unit="s", low=0.0, high=120.0,
                                 doc="retry InitAPI/GetDevices at start this long (the SDK's intermittent 1015)")
    start_retry_interval: float = param(0.5, unit="s", low=0.01, high=10.0, doc="pause between start attempts")
    init_fingers: bool = param(False, doc="run InitFingers at start: opens and closes the fingers (drops a held "
                                          "object); only needed once after power-up")
    home_on_start: bool = param(False, doc="MoveHome at start when the arm is retracted or not initialised "
                                           "(the arm moves to Kinova's home); false = refuse to start then")
    home_timeout: float = param(30.0, unit="s", low=1.0, high=120.0,
                                doc="longest wait for the arm to report ready after MoveHome")


@register_backend("kinova")
class KinovaBackend(RobotHW):
    """Kinova Jaco (any arm of Kinova's USB SDK with up to 7 actuators). The loop must run at exactly 100 Hz.
    ``sleep`` and ``clock`` [s] pace the start-up retries and the wait after MoveHome (the cycle never waits)."""

    Config = KinovaConfig
    required_rate = 100.0  # [Hz] slower and the arm never reaches the speed; faster fills its 2000-point FIFO

    def __init__(self, limits: RobotLimits, urdf_text: str, sleep: Callable[[float], None] = wall_time.sleep,
                 clock: Callable[[], float] = wall_time.monotonic):
        super().__init__(limits, urdf_text)
        self.sleep, self.clock = sleep, clock

    def init(self, config: KinovaConfig, time: float) -> None:
        if self.limits.arm.count > ACTUATORS:
            raise HardwareError(f"the Kinova SDK drives at most {ACTUATORS} actuators, the arm has {self.limits.arm.count}")
        self.config = config
        self.usb = require_kinova_device() if config.check_usb else []
        self.sdk = KinovaSdk(config.sdk_path)
        self.unwrapper = AngleUnwrapper(self.limits.arm.lower, self.limits.arm.upper)
        self.points_sent = 0
        self.finger_ticks = np.zeros(self.limits.fingers.count)
        try:
            self._connect(fingers=config.init_fingers, timeout=config.start_timeout)
            self._require_ready(may_home=config.home_on_start)
            self.read(time, 0.0)
        except BaseException:  # a failed or interrupted start leaves no SDK session behind
            self._close_api()
            raise

    def _connect(self, fingers: bool, timeout: float) -> None:
        """InitAPI -> GetDevices (retried for ``timeout`` [s]) -> SetActiveDevice -> StartControlAPI ->
        SetAngularControl (-> InitFingers)."""
        device = self._find_device(timeout)
        self.sdk.call("SetActiveDevice", device)
        self.sdk.call("StartControlAPI")
        self.sdk.call("SetAngularControl")
        if fingers:
            self.sdk.call("InitFingers")
        self.serial = device.SerialNumber.decode(errors="replace")

    def _find_device(self, timeout: float):
        """InitAPI (until it succeeds) then GetDevices (after RefresDevicesList), once every start_retry_interval
        until a device is found or ``timeout`` [s] has passed (one attempt at least)."""
        interval, start = self.config.start_retry_interval, self.clock()
        devices, last_error, initialised, attempts = [], ERROR_NO_DEVICE_FOUND, False, 0
        while True:
            attempts += 1
            try:
                self.sdk.call("RefresDevicesList" if initialised else "InitAPI")
                initialised = True
                devices = self.sdk.devices()
            except KinovaError as exc:
                last_error = exc.code
            if devices or self.clock() + interval > start + timeout:
                break
            self.sleep(interval)
        if not devices:
            tried = f"after {attempts} attempt{'s' if attempts > 1 else ''} in {self.clock() - start:.1f} s"
            if self.usb:
                raise HardwareError(f"USB busy: another program holds the arm (USB lists it at {', '.join(self.usb)} "
                                    f"but the SDK reports {error_name(last_error)} {tried})")
            raise HardwareError(f"no Jaco found by the Kinova SDK: {error_name(last_error)} {tried}; check power "
                                f"and cable")
        serials = [d.SerialNumber.decode(errors="replace") for d in devices]
        if not self.config.serial:
            return devices[0]
        if self.config.serial not in serials:
            raise HardwareError(f"serial: no arm {self.config.serial!r}; connected arms are: " + ", ".join(serials))
        return devices[serials.index(self.config.serial)]

    def _retract_type(self) -> int:
        return self.sdk.read("GetQuickStatus", QuickStatus).RetractType

    def _require_ready(self, may_home: bool) -> None:
        """HardwareError unless QuickStatus says the arm is ready (or, with ``may_home``, MoveHome made it so)."""
        state = self._retract_type()
        if state in READY_RETRACT_TYPES:
            return
        if not may_home:
            raise HardwareError(f"the arm is not ready to stream: QuickStatus {retract_type_name(state)}; bring it to "
                                "its ready position with the joystick's home button, or start with "
                                "~kinova/home_on_start: true (MoveHome: the arm moves)")
        self.sdk.call("MoveHome")
        deadline = self.clock() + self.config.home_timeout
        while state not in READY_RETRACT_TYPES:
            if self.clock() > deadline:
                raise HardwareError(f"MoveHome: the arm is still {retract_type_name(state)} after "
                                    f"{self.config.home_timeout:g} s (~kinova/home_timeout)")
            self.sleep(self.config.start_retry_interval)
            state = self._retract_type()
        self.sdk.call("SetAngularControl")  # homing ran Kinova's own position control

    def _close_api(self) -> None:
        try:
            self.sdk.call("CloseAPI")
        except KinovaError:
            pass  # the session is gone anyway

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
        s.arm_velocity = np.radians(velocity / REPORTED_VELOCITY_SCALE)
        s.arm_effort = force  # [N m]
        f = self.limits.fingers
        self.finger_ticks = np.array([fingers.Finger1, fingers.Finger2, fingers.Finger3][:f.count], float)
        closure = np.clip(self.finger_ticks / self.config.finger_closed, 0.0, 1.0)
        s.finger_position = f.lower + closure * (f.upper - f.lower)
        s.finger_velocity = np.zeros(f.count)
        s.finger_effort = np.zeros(f.count)
        s.stamp = float(time)

    def write(self, time: float, period: float) -> None:
        """One ANGULAR_VELOCITY point: the arm's velocity [deg/s] and, in VELOCITY_MODE, the finger velocities
        [ticks/s] towards the gripper command, so that the fingers too stop when the stream stops."""
        point = TrajectoryPoint()
        point.Position.Type = ANGULAR_VELOCITY
        for i, v in enumerate(np.degrees(self.command.velocity)):
            setattr(point.Position.Actuators, f"Actuator{i + 1}", float(v))
        point.Position.HandMode = VELOCITY_MODE
        target = float(np.clip(self.command.gripper, 0.0, 1.0)) * self.config.finger_closed
        speed = self.config.finger_speed
        for i, v in enumerate(np.clip(FINGER_GAIN * (target - self.finger_ticks), -speed, speed)):
            setattr(point.Position.Fingers, f"Finger{i + 1}", float(v))
        self.sdk.call("SendAdvanceTrajectory", point)
        self.points_sent += 1

    def reconnect(self, time: float) -> None:
        """CloseAPI, then one attempt at the start sequence without InitFingers or homing (the loop retries), the
        ready check, and drop any queued points: the arm does not move until the next command."""
        self._close_api()
        self._connect(fingers=False, timeout=0.0)
        self._require_ready(may_home=False)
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
