"""The Kinova backend against a fake SDK with the real C ABI (compiled here with gcc): start sequence, units,
struct contents, the 100 Hz stream, the watchdog stop and the reaction to each injected fault."""
import ctypes
import math
import os
import shutil
import subprocess
import time

import numpy as np
import pytest

from jaco_description.model_paths import urdf_path
from jaco_hand_teleop.errors import HardwareError
from jaco_hand_teleop.config_loading import load_config
from jaco_hand_teleop.urdf_model import load_urdf_file
from jaco_hw_interface import kinova_sdk
from jaco_hw_interface.hardware_loop import HardwareLoop, LoopMode
from jaco_hw_interface.jaco_defaults import JACO_ARM_JOINTS, JACO_FINGER_JOINTS, KINOVA_HOME
from jaco_hw_interface.kinova_backend import KinovaBackend, KinovaConfig
from jaco_hw_interface.rate_pacer import RatePacer
from jaco_hw_interface.robot_hw import CommandError, JointCommand
from jaco_hw_interface.robot_limits import RobotLimits

SOURCE = os.path.join(os.path.dirname(__file__), "fake_kinova_sdk", "fake_kinova_sdk.c")
PERIOD = 0.01
# the fake starts at Kinova's home, in degrees as the SDK reports them
START_DEGREES = [275.29, 167.58, 57.41, 240.83, 82.84, 75.82]


@pytest.fixture(scope="session")
def compiled_sdk(tmp_path_factory):
    if shutil.which("gcc") is None:
        pytest.fail("gcc is needed to build the fake Kinova SDK (apt-packages.txt lists it)")
    out = tmp_path_factory.mktemp("fake_sdk") / "fake.so"
    subprocess.run(["gcc", "-Wall", "-Werror", "-shared", "-fPIC", "-o", str(out), SOURCE, "-lm"], check=True)
    return out


@pytest.fixture
def sdk(compiled_sdk, tmp_path):
    """A private copy of the fake (its own global state) and a handle on its test functions."""
    path = tmp_path / "USBCommandLayerUbuntu.so"
    shutil.copy(compiled_sdk, path)
    lib = ctypes.CDLL(str(path))
    lib.FakeKinova_Calls.restype = ctypes.c_char_p
    lib.FakeKinova_Record.argtypes = [ctypes.c_int, ctypes.POINTER(kinova_sdk.TrajectoryPoint),
                                      ctypes.POINTER(ctypes.c_double)]
    lib.FakeKinova_SetFaults.argtypes = [ctypes.c_char_p]
    lib.FakeKinova_SizeOf.argtypes = [ctypes.c_char_p]
    lib.path = str(path)
    return lib


def _calls(sdk):
    return sdk.FakeKinova_Calls().decode().rstrip(",").split(",")


def _records(sdk):
    out = []
    for i in range(sdk.FakeKinova_RecordCount()):
        point, stamp = kinova_sdk.TrajectoryPoint(), ctypes.c_double()
        sdk.FakeKinova_Record(i, ctypes.byref(point), ctypes.byref(stamp))
        out.append((stamp.value, point))
    return out


def _angles(sdk):
    values = (ctypes.c_double * 7)()
    sdk.FakeKinova_GetAngles(values)
    return np.array(values[:6])


def _fingers(sdk):
    values = (ctypes.c_double * 3)()
    sdk.FakeKinova_GetFingers(values)
    return np.array(values[:])


class SteppedClock:
    """A clock [s] that only advances when slept on, recording the sleeps."""

    def __init__(self):
        self.now, self.sleeps = 0.0, []

    def __call__(self):
        return self.now

    def sleep(self, seconds):
        self.sleeps.append(seconds)
        self.now += seconds


def _backend(sdk, clock=None, **config):
    limits = RobotLimits.from_urdf(load_urdf_file(urdf_path()), JACO_ARM_JOINTS, JACO_FINGER_JOINTS)
    backend = KinovaBackend(limits, "", **(dict(sleep=clock.sleep, clock=clock) if clock else {}))
    backend.init(load_config(KinovaConfig, dict(dict(sdk_path=sdk.path, check_usb=False), **config)), 0.0)
    return backend


def _loop(backend):
    return HardwareLoop(backend, watchdog_timeout=0.05, home=KINOVA_HOME, homing_speed_fraction=0.3,
                        reconnect_interval=0.1)


def _stream(loop, seconds, velocity=None, t0=0.0):
    """Run the loop in real time at 100 Hz with the node's pacer; returns the loop's last time [s]."""
    start = time.monotonic()
    pacer = RatePacer(PERIOD, time.monotonic, time.sleep)
    t = t0
    while time.monotonic() - start < seconds:
        t = t0 + pacer.wait() - start
        if velocity is not None:
            try:
                loop.command_velocity(velocity, t)
            except CommandError:
                pass  # refused while in FAULT or HOLDING, as the node would warn
        loop.update(t, PERIOD)
    return t


def test_struct_layouts_match_the_c_compiler_and_kinova_sizes(sdk):
    documented = dict(AngularInfo=28, FingersPosition=12, CartesianInfo=24, AngularPosition=40, UserPosition=76,
                      Limitation=36, TrajectoryPoint=120, KinovaDevice=60, QuickStatus=14, SensorsInfo=60)
    for name, size in documented.items():
        assert ctypes.sizeof(getattr(kinova_sdk, name)) == size == sdk.FakeKinova_SizeOf(name.encode()), name


def test_start_sequence_is_kinovas_and_angles_come_back_in_radians(sdk):
    backend = _backend(sdk)
    assert _calls(sdk) == ["InitAPI", "GetDevices", "SetActiveDevice", "StartControlAPI", "SetAngularControl",
                           "GetQuickStatus"]
    assert backend.serial == "PJ00900006161250001"
    assert backend.state.arm_position.tolist() == pytest.approx(np.radians(START_DEGREES), abs=1e-5)
    assert backend.state.arm_effort.tolist() == pytest.approx([0.5, 1.0, 1.5, 2.0, 2.5, 3.0])


def test_a_start_never_moves_the_fingers_unless_init_fingers_is_set(sdk):
    sdk.FakeKinova_SetFingers((ctypes.c_double * 3)(5000.0, 5000.0, 5000.0))  # holding an object
    loop = _loop(_backend(sdk))
    assert "InitFingers" not in _calls(sdk)
    _stream(loop, 0.3, [0.1, 0, 0, 0, 0, 0])
    assert _fingers(sdk) == pytest.approx([5000.0] * 3, abs=1.0)  # the held closure is kept
    _backend(sdk, init_fingers=True)
    assert _calls(sdk).count("InitFingers") == 1
def test_raw_angles_beyond_a_turn_are_unwrapped_and_stay_continuous(sdk):
    backend = _backend(sdk)
    sdk.FakeKinova_SetAngles((ctypes.c_double * 7)(275.29 + 720, 167.58 - 360, 57.41, 359.9, 82.84, 75.82, 0))
    backend.unwrapper.previous = None  # as after a fresh start with these raw readings
    backend.read(0.0, PERIOD)
    q = backend.state.arm_position
    assert q[:3].tolist() == pytest.approx(np.radians([275.29, 167.58, 57.41]), abs=1e-5)
    sdk.FakeKinova_SetAngles((ctypes.c_double * 7)(275.29 + 720, 167.58 - 360, 57.41, 360.1, 82.84, 75.82, 0))
    backend.read(0.01, PERIOD)
    assert backend.state.arm_position[3] - q[3] == pytest.approx(math.radians(0.2), abs=1e-5)


def test_stream_is_100_hz_angular_velocity_in_degrees_per_second_with_finger_velocities(sdk):
    loop = _loop(_backend(sdk))
    loop.command_gripper(0.5)
    velocity = [0.1, -0.05, 0.08, 0.2, -0.2, 0.3]  # [rad/s]
    before = _angles(sdk)
    _stream(loop, 1.0, velocity)
    moved = _angles(sdk) - before
    records = _records(sdk)
    point = records[-1][1].Position
    # kinova-ros's joint-velocity points carry no finger position target; the fingers ride in the same point as
    # velocities (VELOCITY_MODE), so they stop with the stream
    assert point.Type == kinova_sdk.ANGULAR_VELOCITY
    assert all(p.Position.HandMode == kinova_sdk.VELOCITY_MODE for _, p in records)
    sent = [getattr(point.Actuators, f"Actuator{i}") for i in range(1, 8)]
    assert sent == pytest.approx(list(np.degrees(velocity)) + [0.0], rel=1e-6)
    first = records[0][1].Position.Fingers
    assert [first.Finger1, first.Finger2, first.Finger3] == pytest.approx([3000.0] * 3)  # finger_speed [ticks/s]
    intervals = np.diff([stamp for stamp, _ in records])
    assert np.median(intervals) == pytest.approx(PERIOD, abs=0.005)  # a sanity bound (2 shared cores): bench/ times it
    assert sdk.FakeKinova_MaxFifo() <= 10  # the FIFO never fills (bench/ measures its depth): the arm stops with the stream
    # the fake integrates what it received (10 ms of motion per point): every joint moved in proportion to its
    # commanded deg/s, for at most the 1 s streamed (less when late points let the FIFO run dry, as on the arm)
    seconds_of_motion = moved / np.degrees(velocity)
    assert seconds_of_motion == pytest.approx(np.full(6, seconds_of_motion[0]), rel=1e-3)
    assert 0.3 < seconds_of_motion[0] <= 1.0 + PERIOD
    # the fingers go on to half closure (3400 ticks of finger_closed 6800) at 3000 ticks/s after the arm stopped,
    # without overshoot
    fingers = [_fingers(sdk)]
    while abs(fingers[-1][0] - 3400.0) > 20.0 and len(fingers) < 20:
        _stream(loop, 0.1, None)
        fingers.append(_fingers(sdk))
    assert fingers[-1] == pytest.approx([3400.0] * 3, abs=20.0) and np.max(fingers) < 3420.0


def test_reported_velocity_is_the_true_speed_although_the_sdk_reports_half(sdk):
    backend = _backend(sdk)
    backend.command = JointCommand.stop(backend.state.arm_position, 0.0)
    backend.command.velocity = np.array([0.2, 0, 0, 0, -0.3, 0])  # [rad/s]
    for _ in range(60):  # 0.6 s of motion queued at once: the fake plays it whatever this process's timing
        backend.write(0.0, PERIOD)
    time.sleep(0.1)
    start, before = time.monotonic(), _angles(sdk)
    time.sleep(0.3)
    backend.read(0.4, PERIOD)
    speed = np.radians(_angles(sdk) - before) / (time.monotonic() - start)  # finite differences [rad/s]
    assert speed[[0, 4]] == pytest.approx([0.2, -0.3], rel=0.05)
    assert backend.state.arm_velocity == pytest.approx(speed, rel=0.05, abs=1e-6)  # half would be 50 % off


def test_when_commands_stop_the_stream_goes_to_zero_and_the_arm_stops(sdk):
    loop = _loop(_backend(sdk))
    t = _stream(loop, 0.3, [0.2, 0, 0, 0, 0, 0])
    last_command = t
    _stream(loop, 0.3, None, t0=t)
    after = [(stamp, p.Position.Actuators.Actuator1) for stamp, p in _records(sdk)]
    t_last_command = [s for s, v in after if v != 0.0][-1]
    assert all(v == 0.0 for s, v in after if s > t_last_command)
    assert loop.watchdog.trips == 1 and last_command > 0
    resting = _angles(sdk)
    time.sleep(0.05)
    assert _angles(sdk) == pytest.approx(resting)


def test_intermittent_1015_at_start_is_retried_at_a_steady_pace(sdk):
    sdk.FakeKinova_SetFaults(b"init1015=2,start1015=2")
    clock = SteppedClock()
    backend = _backend(sdk, clock, start_retry_interval=0.25, start_timeout=5.0)
    assert _calls(sdk)[:8] == ["InitAPI", "InitAPI", "InitAPI", "GetDevices", "RefresDevicesList", "GetDevices",
                               "RefresDevicesList", "GetDevices"]
    assert clock.sleeps == [0.25] * 4  # one pause between attempts, none after the success
    assert backend.serial


def test_no_device_within_the_start_timeout_gives_one_clear_line_and_closes_the_api(sdk):
    sdk.FakeKinova_SetFaults(b"nodevice=1")
    clock = SteppedClock()
    with pytest.raises(HardwareError, match=r"^no Jaco found by the Kinova SDK: ERROR_NO_DEVICE_FOUND \(1015\) "
                                            r"after 11 attempts in 5\.0 s; check power and cable$"):
        _backend(sdk, clock, start_retry_interval=0.5, start_timeout=5.0)
    assert clock.now == pytest.approx(5.0) and _calls(sdk)[-1] == "CloseAPI"


def test_a_failed_or_interrupted_start_closes_the_api(sdk):
    with pytest.raises(HardwareError, match="serial: no arm 'PJ1'; connected arms are: PJ00900006161250001"):
        _backend(sdk, serial="PJ1")
    assert _calls(sdk)[-1] == "CloseAPI"

    class Interrupted(SteppedClock):
        def sleep(self, seconds):
            raise KeyboardInterrupt  # SIGINT during the paced retries

    sdk.FakeKinova_SetFaults(b"nodevice=1")
    with pytest.raises(KeyboardInterrupt):
        _backend(sdk, Interrupted())
    assert _calls(sdk)[-2:] == ["GetDevices", "CloseAPI"]


@pytest.mark.parametrize("retract_type, state", [(3, "RETRACT_STANDBY"), (6, "NOT_INITIALIZED")])
def test_an_arm_that_is_not_ready_refuses_to_start_or_is_homed_when_asked(sdk, retract_type, state):
    sdk.FakeKinova_SetFaults(f"retract={retract_type}".encode())
    moved = (ctypes.c_double * 7)(10.0, 150.0, 30.0, 200.0, 90.0, 0.0, 0.0)
    sdk.FakeKinova_SetAngles(moved)
    with pytest.raises(HardwareError, match=rf"^the arm is not ready to stream: QuickStatus {state} "
                                            rf"\({retract_type}: .*home_on_start: true"):
        _backend(sdk)
    assert "MoveHome" not in _calls(sdk) and _calls(sdk)[-1] == "CloseAPI"
    backend = _backend(sdk, home_on_start=True)
    calls = _calls(sdk)
    assert calls[calls.index("MoveHome") - 1] == "GetQuickStatus"
    assert calls[calls.index("MoveHome") + 1:][:2] == ["GetQuickStatus", "SetAngularControl"]
    assert backend.state.arm_position.tolist() == pytest.approx(np.radians(START_DEGREES), abs=1e-5)  # at home
def test_arm_on_usb_but_not_in_the_sdk_means_usb_busy(sdk, monkeypatch):
    import jaco_hw_interface.kinova_backend as kinova_backend
    monkeypatch.setattr(kinova_backend, "require_kinova_device", lambda: ["1:7"])
    sdk.FakeKinova_SetFaults(b"nodevice=1")
    with pytest.raises(HardwareError, match="USB busy: another program holds the arm"):
        _backend(sdk, SteppedClock(), check_usb=True)


def test_missing_sdk_names_the_path_and_the_parameter(tmp_path):
    with pytest.raises(HardwareError, match=r"Kinova SDK not found at .*nowhere\.so: set ~kinova/sdk_path"):
        kinova_sdk.KinovaSdk(str(tmp_path / "nowhere.so"))


def test_comm_timeout_mid_run_stops_reports_and_reconnects_without_moving(sdk):
    sdk.FakeKinova_SetFaults(b"comm1022=10,reinitfail=1")
    loop = _loop(_backend(sdk))
    t = 0.0
    while loop.mode is not LoopMode.FAULT and t < 2.0:  # the 10th point fails
        t = _stream(loop, 0.05, [0.2, 0, 0, 0, 0, 0], t0=t)
    assert loop.mode is LoopMode.FAULT and loop.counters["faults"] == 1
    assert loop.last_fault == "Kinova SDK SendAdvanceTrajectory failed: ERROR_COMM_TIMEOUT (1022)"
    received, sends = len(_records(sdk)), sdk.FakeKinova_SendCount()
    assert received == 9
    t = _stream(loop, 0.3, None, t0=t)  # reconnection attempts every 0.1 s: the first fails (1015), then it works
    assert loop.mode is LoopMode.HOLDING and loop.counters["reconnects"] == 1
    # the first attempt's InitAPI fails; the second redoes the start sequence without InitFingers, checks the arm
    # is ready, drops the FIFO
    assert _calls(sdk)[6:] == ["CloseAPI", "InitAPI", "CloseAPI", "InitAPI", "GetDevices", "SetActiveDevice",
                               "StartControlAPI", "SetAngularControl", "GetQuickStatus", "EraseAllTrajectories"]
    resumed = [p.Position.Actuators for _, p in _records(sdk)[received:]]
    assert resumed and all(a.Actuator1 == 0.0 for a in resumed)  # on hold after reconnecting: zero only
    assert sdk.FakeKinova_SendCount() - sends == len(resumed)   # nothing was sent while the link was down
