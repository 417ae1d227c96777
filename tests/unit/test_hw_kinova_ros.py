"""The kinova_ros backend without ROS: kinova_msgs md5sums against kinova-ros's generated code, deg/s on the wire,
the driver's names, the 10 Hz states advanced between samples, staleness as a link fault, finger goals, homing."""
import math
import struct

import numpy as np
import pytest

from jaco_hand_teleop.errors import ConfigError, HardwareError
from jaco_hw_interface.backend_registry import backend_class
from jaco_hw_interface.hardware_loop import HardwareLoop, LoopMode
from jaco_hw_interface.hw_interface_config import load_hw_interface_config
from jaco_hw_interface.kinova_ros_backend import KinovaRosBackend, KinovaRosConfig
from jaco_hw_interface.kinova_ros_state import (DeadReckoning, DriverSample, FingerGoalPolicy, driver_joint_names,
                                                joint_velocity_fields, select_joints)
from hw_support import TEST_URDF, test_limits

PERIOD = 0.01  # [s]
DRIVER_PERIOD = 0.1  # [s] kinova-ros's status_interval_seconds


def test_message_md5sums_are_kinova_ros_ones():
    from jaco_hw_interface import kinova_ros_msgs as k
    # from kinova-ros's generated code (rosserial / roseus headers of kinova_msgs); the action goal's from Debian's
    # /usr/lib/actionlib_msgs/genaction.py run on SetFingersPosition.action, then genmsg's compute_md5
    assert k.JointVelocity._md5sum == "bf16c4e5154848a0767d1aaab0a4796b"
    assert k.FingerPosition._md5sum == "f56891e5dcd1900989f764a9b845c8e5"
    assert k.HomeArm._md5sum == "46e470f2c1a7177398c57a43eafe8d67"
    assert k.SetFingersPositionActionGoal._md5sum == "03a27b43057751da237ef6f97e30dbf9"
    assert k.JointVelocity._type == "kinova_msgs/JointVelocity"


def test_joint_velocity_goes_out_as_seven_float32_in_degrees_per_second():
    from io import BytesIO
    from jaco_hw_interface import kinova_ros_msgs as k
    fields = joint_velocity_fields([0.5, -1.0, 0.0])
    buffer = BytesIO()
    k.JointVelocity(**fields).serialize(buffer)
    values = struct.unpack("<7f", buffer.getvalue())
    assert values[:2] == pytest.approx([0.5 * 180 / math.pi, -180 / math.pi], rel=1e-6)
    assert values[2:] == (0.0,) * 5
    with pytest.raises(ValueError, match="7 joints, the arm has 8"):
        joint_velocity_fields(np.zeros(8))


def test_driver_names_and_selection_by_name():
    arm, fingers = driver_joint_names("left", 3, 2)
    assert arm == ["left_joint_1", "left_joint_2", "left_joint_3"]
    assert fingers == ["left_joint_finger_1", "left_joint_finger_2"]
    names = ["left_joint_2", "left_joint_1", "left_joint_3"]
    assert list(select_joints(names, [2.0, 1.0, 3.0], arm, "t")) == [1.0, 2.0, 3.0]
    with pytest.raises(ValueError, match="t lacks left_joint_finger_1, left_joint_finger_2; it has: left_joint_2"):
        select_joints(names, [2.0, 1.0, 3.0], fingers, "t")


def test_a_foreign_clock_stamp_falls_back_to_the_arrival():
    sample = DriverSample(100.0, 100.02, np.zeros(1), np.zeros(1), np.zeros(1))
    assert sample.measured_at(0.25) == 100.0
    assert DriverSample(50.0, 100.0, *[np.zeros(1)] * 3).measured_at(0.25) == 100.0
    assert DriverSample(0.0, 100.0, *[np.zeros(1)] * 3).measured_at(0.25) == 100.0


def test_dead_reckoning_runs_each_point_for_10_ms_like_the_arms_fifo():
    r = DeadReckoning(horizon=0.25, point_duration=0.01)
    r.sent(-0.005, [0.2])  # half of it is in the measurement
    r.measured(0.0, [1.0])
    assert r.estimate(0.02)[0] == pytest.approx(1.0 + 0.2 * 0.005)  # the point ended at 0.005
    r.sent(0.05, [-0.1])
    r.sent(0.052, [-0.1])  # sent early: runs after the one before, 0.06 .. 0.07
    assert r.estimate(0.065)[0] == pytest.approx(1.001 - 0.1 * 0.015)
    assert r.estimate(10.0)[0] == pytest.approx(1.001 - 0.1 * 0.02)
    assert r.velocity(0.065)[0] == -0.1 and r.velocity(0.071)[0] == -0.1 and r.velocity(0.2)[0] == 0.0
    r.sent(0.1, [0.3])
    assert r.estimate(0.5)[0] == pytest.approx(1.001 - 0.002 + 0.003)
    r.measured(0.103, [2.0])  # the next sample replaces the estimate; the running point's rest carries on
    assert r.estimate(0.2)[0] == pytest.approx(2.0 + 0.3 * 0.007)
    late = DeadReckoning(horizon=0.25, point_duration=0.01)
    late.measured(0.0, [0.0])
    for t in np.arange(0.0, 0.1, 0.015):  # a late loop: points 15 ms apart move the arm 10 ms each
        late.sent(t, [1.0])
    assert late.estimate(0.2)[0] == pytest.approx(0.07)
    assert late.estimate(1.0)[0] == pytest.approx(0.07)  # and nothing after the stream stopped


def test_finger_goals_only_for_real_changes_and_not_too_often():
    p = FingerGoalPolicy(step=0.05, interval=1.0, closure=0.0)
    assert not p.due(0.02, 0.0)
    assert p.due(1.0, 0.1)
    assert not p.due(0.0, 0.5)  # too soon after the last
    assert p.due(0.0, 1.2) and p.goals == 2


class FakeLink:
    """A kinova-ros driver in memory: integrates the deg/s it receives; ``publish`` makes a joint state sample."""

    state_topic = "/arm_driver/out/joint_state"
    home_service = "/arm_driver/in/home_arm"

    def __init__(self, prefix, arm_names, finger_names, start=(6.3832, 0.2, -0.1), finger=0.0):
        self.prefix, self.arm_names, self.finger_names = prefix, arm_names, finger_names
        self.q = np.array(start, float)  # [rad] raw: joint 1 one turn beyond its [0, 2 pi) reading
        self.finger = finger  # [rad] driver scale
        self.sample = None
        self.bad_state = ""
        self.velocities, self.finger_goals, self.homed, self.closed = [], [], 0, False
        self.alive = True

    def publish(self, time):
        if self.alive:
            self.sample = DriverSample(time, time, self.q.copy(), np.array([self.finger]), np.zeros(self.q.size))

    def latest(self):
        return self.sample

    def send_velocity(self, fields):
        self.velocities.append(fields)
        self.q = self.q + np.radians([fields[f"joint{i + 1}"] for i in range(self.q.size)]) * PERIOD

    def send_fingers(self, ticks, goal_id):
        self.finger_goals.append(list(ticks))

    def home(self, timeout):
        self.homed += 1
        self.q = np.array([4.8, 1.0, -0.5]) % (2 * np.pi)

    def close(self):
        self.closed = True


class Clock:
    def __init__(self):
        self.now = 0.0

    def sleep(self, seconds):
        self.now += seconds


def make_backend(link_holder, clock=None, config=None, publish_at_start=True, **link_kwargs):
    clock = clock or Clock()

    def factory(prefix, arm_names, finger_names):
        link = FakeLink(prefix, arm_names, finger_names, **link_kwargs)
        if publish_at_start:
            link.publish(0.0)
        link_holder.append(link)
        return link

    backend = KinovaRosBackend(test_limits(), TEST_URDF, link_factory=factory, sleep=clock.sleep,
                               clock=lambda: clock.now)
    backend.init(config or KinovaRosConfig(prefix="arm"), 0.0)
    return backend, link_holder[0]


def make_loop(backend):
    return HardwareLoop(backend, watchdog_timeout=0.05, home=[0.0, 0.0, 0.0], homing_speed_fraction=0.3,
                        reconnect_interval=1.0)


def run(loop, link, start, seconds, velocity=None):
    """Cycles from ``start`` [s] for ``seconds``, the driver sampling every 0.1 s; returns the end time."""
    steps = int(round(seconds / PERIOD))
    for k in range(steps):
        t = start + k * PERIOD
        if velocity is not None:
            loop.command_velocity(velocity, t)
        if k % int(DRIVER_PERIOD / PERIOD) == 0:
            link.publish(t)
        loop.update(t, PERIOD)
    return start + steps * PERIOD


def test_registered_with_the_100_hz_rate_and_its_config_section():
    assert backend_class("kinova_ros") is KinovaRosBackend
    _, cls, cfg = load_hw_interface_config({"type": "kinova_ros", "kinova_ros": {"prefix": "left"}}, "hw_interface")
    assert cls is KinovaRosBackend and cfg.prefix == "left"
    with pytest.raises(ConfigError, match="the kinova_ros backend needs exactly 100 Hz"):
        load_hw_interface_config({"type": "kinova_ros", "rate": 10.0}, "hw_interface")


def test_a_missing_driver_is_one_line_naming_its_topic_after_the_start_timeout():
    clock = Clock()
    with pytest.raises(HardwareError, match=r"no joint state on /arm_driver/out/joint_state at start within 2 s; "
                                            r"is the kinova-ros driver running"):
        make_backend([], clock, KinovaRosConfig(prefix="arm", start_timeout=2.0), publish_at_start=False)
    assert clock.now == pytest.approx(2.0, abs=0.03)


def test_raw_angles_are_mapped_into_the_urdf_ranges_and_fingers_scaled():
    backend, _ = make_backend([], finger=1.3963 / 2)
    assert backend.state.arm_position == pytest.approx([6.3832 - 2 * np.pi, 0.2, -0.1])
    assert backend.state.finger_position == pytest.approx([0.6])  # half closed, URDF finger 0 .. 1.2


def test_velocity_reaches_the_driver_in_deg_per_s_and_joint_states_follow_between_samples():
    backend, link = make_backend([])
    loop = make_loop(backend)
    t = run(loop, link, 0.0, 1.0, velocity=[0.3, 0.0, -0.2])
    assert link.velocities[-1]["joint1"] == pytest.approx(math.degrees(0.3))
    assert link.velocities[-1]["joint3"] == pytest.approx(math.degrees(-0.2))
    # between two driver samples the published position tracks the driver's integrated one, not a staircase
    for _ in range(5):
        loop.command_velocity([0.3, 0.0, -0.2], t)
        loop.update(t, PERIOD)
        t += PERIOD
        truth = link.q - np.array([2 * np.pi, 0, 0])
        assert backend.state.arm_position == pytest.approx(truth, abs=0.3 * PERIOD + 1e-9)
    assert backend.state.arm_velocity == pytest.approx([0.3, 0.0, -0.2])


def test_watchdog_zeroes_the_stream_when_commands_stop():
    backend, link = make_backend([])
    loop = make_loop(backend)
    t = run(loop, link, 0.0, 0.5, velocity=[0.3, 0.0, 0.0])
    moving = len(link.velocities)
    run(loop, link, t, 0.2)
    first_zero = next(k for k, f in enumerate(link.velocities[moving:]) if f["joint1"] == 0.0)
    # the last command was fed at t - PERIOD: stale after 0.05 s, then 0.3 rad/s down at 15 rad/s^2 (0.02 s)
    assert (first_zero + 1) * PERIOD <= 0.05 + 0.02 + PERIOD + 1e-9
    assert all(all(v == 0.0 for v in f.values()) for f in link.velocities[moving + first_zero:])


def test_a_silent_driver_is_a_fault_and_a_fresh_state_reconnects_into_hold():
    backend, link = make_backend([])
    loop = make_loop(backend)
    t = run(loop, link, 0.0, 0.5, velocity=[0.3, 0.0, 0.0])
    link.alive = False
    last_sample = link.sample.arrival
    faults = []
    for k in range(40):
        result = loop.update(t + k * PERIOD, PERIOD)
        if result.fault:
            faults.append(t + k * PERIOD)
    assert faults and faults[0] - last_sample == pytest.approx(0.25, abs=PERIOD + 1e-9)
    assert "no joint state from the kinova-ros driver on /arm_driver/out/joint_state" in loop.last_fault
    assert all(v == 0.0 for v in link.velocities[-1].values())  # the stop went out
    sent = len(link.velocities)
    t = faults[-1] + PERIOD
    link.alive = True
    for k in range(150):
        if k % 10 == 0:
            link.publish(t + k * PERIOD)
        loop.update(t + k * PERIOD, PERIOD)
    assert loop.mode is LoopMode.HOLDING and loop.counters["reconnects"] == 1
    assert all(all(v == 0.0 for v in f.values()) for f in link.velocities[sent:])


def test_gripper_sends_one_finger_goal_in_ticks():
    backend, link = make_backend([])
    loop = make_loop(backend)
    loop.command_gripper(1.0)
    run(loop, link, 0.0, 0.5)
    assert link.finger_goals == [[6800.0]]


def test_home_on_start_calls_the_driver_and_waits_for_a_state_after_it():
    holder = []
    clock = Clock()

    def publish_later(seconds):
        clock.now += seconds
        if holder and holder[0].homed:
            holder[0].publish(clock.now)

    backend = KinovaRosBackend(test_limits(), TEST_URDF, sleep=publish_later, clock=lambda: clock.now,
                               link_factory=lambda *a: holder.append(FakeLink(*a)) or holder[0].publish(0.0)
                               or holder[0])
    backend.init(KinovaRosConfig(prefix="arm", home_on_start=True), 0.0)
    assert holder[0].homed == 1
    assert backend.state.arm_position == pytest.approx([4.8, 1.0, -0.5])  # the wrist's raw 2 pi - 0.5 back in range


def test_home_on_start_waits_until_the_arm_rests_and_gives_up_after_home_timeout():
    holder = []
    clock = Clock()

    def still_moving(seconds):  # the driver returned from in/home_arm but its arm keeps moving
        clock.now += seconds
        holder[0].q = holder[0].q + 0.01
        holder[0].publish(clock.now)

    backend = KinovaRosBackend(test_limits(), TEST_URDF, sleep=still_moving, clock=lambda: clock.now,
                               link_factory=lambda *a: holder.append(FakeLink(*a)) or holder[0].publish(0.0)
                               or holder[0])
    with pytest.raises(HardwareError, match=r"the arm has not come to rest within 3 s after /arm_driver/in/home_arm"):
        backend.init(KinovaRosConfig(prefix="arm", home_on_start=True, home_timeout=3.0), 0.0)
    assert clock.now == pytest.approx(3.0, abs=0.03)


def test_close_releases_the_link():
    backend, link = make_backend([])
    backend.close()
    assert link.closed
