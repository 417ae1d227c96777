"""ctypes binding of Kinova's USB SDK (``USBCommandLayerUbuntu.so``): struct layouts, constants, error names and
the few functions the backend calls. The C API is ``extern "C"``; C++ references are pointers; 1 = success."""
import ctypes
import os
from ctypes import POINTER, Structure, c_char, c_float, c_int, c_ubyte

from jaco_hand_teleop.errors import HardwareError

NO_ERROR_KINOVA = 1
ERROR_NAMES = {1015: "ERROR_NO_DEVICE_FOUND", 1022: "ERROR_COMM_TIMEOUT", 2101: "ERROR_API_NOT_INITIALIZED"}
ERROR_NO_DEVICE_FOUND, ERROR_COMM_TIMEOUT, ERROR_API_NOT_INITIALIZED = 1015, 1022, 2101
# POSITION_TYPE
ANGULAR_POSITION, CARTESIAN_VELOCITY, ANGULAR_VELOCITY = 2, 7, 8
# HAND_MODE
HAND_NOMOVEMENT, POSITION_MODE, VELOCITY_MODE = 0, 1, 2
# RETRACT_TYPE (QuickStatus.RetractType): where the arm is in its retract/ready cycle
RETRACT_TYPES = {0: ("NORMAL_TO_READY", "moving to the ready position"), 1: ("READY_STANDBY", "at the ready position"),
                 2: ("READY_TO_RETRACT", "retracting"), 3: ("RETRACT_STANDBY", "retracted"),
                 4: ("RETRACT_TO_READY", "leaving the retracted position"),
                 5: ("NORMAL_STANDBY", "initialised, anywhere in the workspace"),
                 6: ("NOT_INITIALIZED", "not initialised")}
READY_RETRACT_TYPES = (1, 5)  # the states from which the backend streams (not retracted, not moving on its own)
# velocity from GetAngularVelocity is half the real speed (a firmware quirk; kinova-ros doubles it too)
REPORTED_VELOCITY_SCALE = 0.5
MAX_KINOVA_DEVICE = 20


def _floats(*names):
    return [(name, c_float) for name in names]


class AngularInfo(Structure):
    _fields_ = _floats(*(f"Actuator{i}" for i in range(1, 8)))


class FingersPosition(Structure):
    _fields_ = _floats("Finger1", "Finger2", "Finger3")


class CartesianInfo(Structure):
    _fields_ = _floats("X", "Y", "Z", "ThetaX", "ThetaY", "ThetaZ")


class AngularPosition(Structure):
    _fields_ = [("Actuators", AngularInfo), ("Fingers", FingersPosition)]


class UserPosition(Structure):
    _fields_ = [("Type", c_int), ("Delay", c_float), ("CartesianPosition", CartesianInfo),
                ("Actuators", AngularInfo), ("HandMode", c_int), ("Fingers", FingersPosition)]


class Limitation(Structure):
    _fields_ = _floats(*(f"{kind}Parameter{i}" for kind in ("speed", "force", "acceleration") for i in (1, 2, 3)))


class TrajectoryPoint(Structure):
    _fields_ = [("Position", UserPosition), ("LimitationsActive", c_int), ("SynchroType", c_int),
                ("Limitations", Limitation)]


class KinovaDevice(Structure):
    _fields_ = [("SerialNumber", c_char * 20), ("Model", c_char * 20), ("VersionMajor", c_int),
                ("VersionMinor", c_int), ("VersionRelease", c_int), ("DeviceType", c_int), ("DeviceID", c_int)]


class QuickStatus(Structure):
    _fields_ = [(name, c_ubyte) for name in (
        "Finger1Status", "Finger2Status", "Finger3Status", "RetractType", "RetractComplexity", "ControlEnableStatus",
        "ControlActiveModule", "ControlFrameType", "CartesianFaultState", "ForceControlStatus",
        "CurrentLimitationStatus", "RobotType", "RobotEdition", "TorqueSensorsStatus")]


class SensorsInfo(Structure):
    _fields_ = _floats("Voltage", "Current", "AccelerationX", "AccelerationY", "AccelerationZ",
                       *(f"ActuatorTemp{i}" for i in range(1, 8)), "FingerTemp1", "FingerTemp2", "FingerTemp3")


_VOID_FUNCTIONS = ("InitAPI", "CloseAPI", "RefresDevicesList", "StartControlAPI", "StopControlAPI", "MoveHome",
                   "InitFingers", "SetAngularControl", "EraseAllTrajectories")
_SIGNATURES = dict(
    {name: [] for name in _VOID_FUNCTIONS},
    GetDevices=[POINTER(KinovaDevice * MAX_KINOVA_DEVICE), POINTER(c_int)],
    SetActiveDevice=[KinovaDevice],
    GetAngularPosition=[POINTER(AngularPosition)], GetAngularVelocity=[POINTER(AngularPosition)],
    GetAngularForce=[POINTER(AngularPosition)], GetAngularCurrent=[POINTER(AngularPosition)],
    SendAdvanceTrajectory=[TrajectoryPoint], SendBasicTrajectory=[TrajectoryPoint],
    GetQuickStatus=[POINTER(QuickStatus)], GetSensorsInfo=[POINTER(SensorsInfo)])


def error_name(code: int) -> str:
    """``NAME (code)`` for a Kinova result code."""
    return f"{ERROR_NAMES.get(code, 'Kinova error')} ({code})"


def retract_type_name(value: int) -> str:
    """``NAME (value: meaning)`` for a QuickStatus.RetractType value."""
    name, meaning = RETRACT_TYPES.get(value, ("unknown RetractType", "not in Kinova's RETRACT_TYPE"))
    return f"{name} ({value}: {meaning})"


class KinovaError(HardwareError):
    """An SDK call returned something other than NO_ERROR_KINOVA."""

    def __init__(self, function: str, code: int):
        super().__init__(f"Kinova SDK {function} failed: {error_name(code)}")
        self.function, self.code = function, code


class KinovaSdk:
    """The loaded library. ``call(name, *args)`` raises :class:`KinovaError` unless the result is 1; ``GetDevices``
    returns a count instead (use :meth:`devices`)."""

    def __init__(self, path: str):
        if os.sep in path and not os.path.exists(path):
            raise HardwareError(f"Kinova SDK not found at {path}: set ~kinova/sdk_path to USBCommandLayerUbuntu.so")
        try:
            self.lib = ctypes.CDLL(path)
        except OSError as exc:
            raise HardwareError(f"Kinova SDK at {path} cannot be loaded ({exc}): set ~kinova/sdk_path") from None
        missing = [name for name in _SIGNATURES if not hasattr(self.lib, name)]
        if missing:
            raise HardwareError(f"{path} is not Kinova's USBCommandLayer: it lacks " + ", ".join(missing))
        for name, argtypes in _SIGNATURES.items():
            function = getattr(self.lib, name)
            function.argtypes, function.restype = argtypes, c_int
        self.path = path

    def call(self, name: str, *args) -> None:
        code = getattr(self.lib, name)(*args)
        if code != NO_ERROR_KINOVA:
            raise KinovaError(name, code)

    def devices(self):
        """The connected devices (list of KinovaDevice); KinovaError when the SDK reports an error."""
        table = (KinovaDevice * MAX_KINOVA_DEVICE)()
        result = c_int(NO_ERROR_KINOVA)
        count = self.lib.GetDevices(ctypes.byref(table), ctypes.byref(result))
        if result.value != NO_ERROR_KINOVA:
            raise KinovaError("GetDevices", result.value)
        return [table[i] for i in range(max(0, min(count, MAX_KINOVA_DEVICE)))]

    def read(self, name: str, struct_type):
        """Call a ``Get*(struct*)`` function and return the filled struct."""
        value = struct_type()
        self.call(name, ctypes.byref(value))
        return value
