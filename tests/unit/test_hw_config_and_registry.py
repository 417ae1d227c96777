"""Backend registry and the node's parameters: unknown types list the known ones, bad values name key and range."""
import os
import re

import numpy as np
import pytest

from jaco_hand_teleop.config_loading import load_yaml_section
from jaco_hand_teleop.errors import ConfigError
from jaco_hw_interface.angle_unwrapping import AngleUnwrapper
from jaco_hw_interface.backend_registry import backend_class, known_backends, register_backend
from jaco_hw_interface.hw_interface_config import load_hw_interface_config
from jaco_hw_interface.kinova_backend import KinovaBackend
from jaco_hw_interface.loop_statistics import LoopStatistics
from jaco_hw_interface.pybullet_backend import PyBulletBackend, PyBulletConfig
from jaco_hw_interface.rate_pacer import RatePacer

CONFIG = os.path.join(os.path.dirname(__file__), "..", "..", "config", "hw_interface.yaml")


def test_builtin_backends_are_registered():
    assert known_backends() == ("kinova", "kinova_ros", "pybullet")
    assert backend_class("pybullet") is PyBulletBackend and backend_class("kinova") is KinovaBackend


def test_unknown_backend_lists_the_known_ones():
    with pytest.raises(ConfigError, match="hw_interface.type: unknown hardware backend 'ur5'; known backends are: "
                                          "kinova, kinova_ros, pybullet"):
        load_hw_interface_config({"type": "ur5"}, "hw_interface")


def test_a_class_that_is_not_a_backend_cannot_register():
    with pytest.raises(TypeError, match="must subclass RobotHW"):
        register_backend("bad")(dict)


def test_backend_section_is_loaded_and_the_other_ignored():
    cfg, cls, backend = load_hw_interface_config(
        {"type": "pybullet", "pybullet": {"physics_rate": 500.0}, "kinova": {"sdk_path": "/x"}}, "hw_interface")
    assert cls is PyBulletBackend and isinstance(backend, PyBulletConfig) and backend.physics_rate == 500.0


@pytest.mark.parametrize("params, message", [
    ({"rate": 0.5}, r"hw_interface.rate: 0.5 is out of range, allowed \[1.0, 1000.0\] Hz"),
    ({"watchdog_timeout": 0.0}, r"hw_interface.watchdog_timeout: 0.0 is out of range, allowed \(0.0, 0.5\] s"),
    ({"watchdog_timeout": 10.0}, r"hw_interface.watchdog_timeout: 10.0 is out of range, allowed \(0.0, 0.5\] s"),
    ({"acceleration_limit": 0.0}, r"hw_interface.acceleration_limit: 0.0 is out of range"),
    ({"absurd_velocity_factor": 0.9}, r"hw_interface.absurd_velocity_factor: 0.9 is out of range"),
    ({"pybullet": 5}, r"hw_interface.pybullet: must be a mapping"),
    ({"pybullet": {"physics_rate": 10.0}}, r"hw_interface.pybullet.physics_rate: 10.0 is out of range"),
    ({"home": [1.0, 2.0]}, r"home has 2 values but arm_joints names 6 joints"),
    ({"type": "kinova", "rate": 50.0}, r"hw_interface.rate: the kinova backend needs exactly 100 Hz, got 50"),
    ({"kinova": {"finger_closed": -1.0}, "type": "kinova"}, r"hw_interface.kinova.finger_closed: -1.0 is out"),
])
def test_bad_values_name_the_key_and_the_allowed_range(params, message):
    with pytest.raises(ConfigError, match=message):
        load_hw_interface_config(params, "hw_interface")


@pytest.mark.parametrize("scalar", [5, "x", [1, 2], 0])
def test_a_scalar_parameter_section_is_one_config_error(scalar):
    # `rosparam set /hw_interface 5` leaves the node's private namespace a number
    expected = "^hw_interface: expected a mapping of parameters, got " + re.escape(repr(scalar))
    with pytest.raises(ConfigError, match=expected):
        load_hw_interface_config(scalar, "hw_interface")


def test_the_shipped_yaml_is_valid():
    cfg, cls, _ = load_hw_interface_config(load_yaml_section(CONFIG, "hw_interface"), "hw_interface")
    assert cfg.rate == 100.0 and cfg.watchdog_timeout == 0.05 and cls is PyBulletBackend


def test_unwrapping_maps_the_first_reading_into_the_joint_range_then_stays_continuous():
    two_pi = 2 * np.pi
    unwrap = AngleUnwrapper([-np.inf, 0.8203], [np.inf, 5.4629])
    assert unwrap.update([4.8 + 2 * two_pi, 2.9 - two_pi]) == pytest.approx([4.8, 2.9])
    assert unwrap.update([two_pi * 3 + 0.1 + 4.8, 2.95]) == pytest.approx([4.9, 2.95])  # crossing a turn: no jump
    assert AngleUnwrapper([0.8203], [5.4629]).update([0.7]) == pytest.approx([0.7])      # just below: not +2 pi


def test_loop_statistics_against_a_known_schedule():
    stats = LoopStatistics(0.01)
    for start in [0.0, 0.01, 0.021, 0.03, 0.04, 0.05]:
        stats.add(start)
    summary = stats.summary()
    assert summary.cycles == 5 and summary.rate == pytest.approx(100.0)
    assert summary.jitter_median == pytest.approx(0.0, abs=1e-12)
    assert summary.jitter_p99 == pytest.approx(0.001, rel=0.05)


class _FakeClock:
    def __init__(self):
        self.now = 0.0

    def __call__(self):
        return self.now

    def sleep(self, seconds):
        self.now += seconds


def test_pacer_keeps_the_schedule_after_a_late_cycle_and_reanchors_after_a_stall():
    clock = _FakeClock()
    pacer = RatePacer(0.01, clock, clock.sleep)
    assert [round(pacer.wait(), 9) for _ in range(3)] == [0.01, 0.02, 0.03]
    clock.now += 0.015  # one late cycle: the next deadline stays on the 10 ms grid
    assert [round(pacer.wait(), 9) for _ in range(2)] == [0.045, 0.05] and pacer.overruns == 0
    clock.now += 0.05  # a stall: no burst of catch-up cycles afterwards
    woke = [round(pacer.wait(), 9) for _ in range(3)]
    assert woke == [0.1, 0.11, 0.12] and pacer.overruns == 1


def test_the_shipped_udev_rule_is_the_one_the_no_jaco_message_names(monkeypatch):
    from jaco_hw_interface import usb_discovery
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
    with open(os.path.join(root, usb_discovery.UDEV_RULE_FILE)) as f:
        rules = [line.strip() for line in f if line.strip() and not line.startswith("#")]
    assert rules == [usb_discovery.UDEV_RULE]
    monkeypatch.setattr(usb_discovery, "find_kinova_devices", lambda: [])
    with pytest.raises(usb_discovery.HardwareError, match="10-kinova-arm.rules"):
        usb_discovery.require_kinova_device()
