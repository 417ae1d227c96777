"""The hand plausibility limits and the camera-period timing on their own, against hand-computed cases."""
import numpy as np
import pytest

from jaco_hand_teleop.config_loading import load_config
from jaco_hand_teleop.control.hand_input_timing import HandInputTiming
from jaco_hand_teleop.control.hand_plausibility import HandPlausibility
from jaco_hand_teleop.control.regulator_config import RegulatorConfig
from jaco_hand_teleop.hand_observation import HandObservation


def palm(t, position, **kw):
    return HandObservation(stamp=t, present=True, position=np.asarray(position, float), confidence=1.0, **kw)


@pytest.fixture
def check():
    return HandPlausibility(load_config(RegulatorConfig, {}).plausibility_limits())


def test_a_fast_real_hand_is_accepted(check):
    """2 m/s (a quick gesture) sampled at 30 Hz: 67 mm per frame, below 3 m/s x 33 ms + 30 mm = 130 mm."""
    for k in range(30):
        assert check.refusal(palm(k / 30, [-0.9 + 2.0 * k / 30, 0.0, 2.5])) is None


def test_a_jump_is_refused_once_then_the_new_place_is_the_reference(check):
    assert check.refusal(palm(0.0, [0.0, 0.0, 0.8])) is None
    assert check.refusal(palm(1 / 30, [0.2, 0.0, 0.8])) == \
        "hand jumped 200 mm in 33 ms (more than 3 m/s): observation refused"
    assert check.refusal(palm(2 / 30, [0.21, 0.0, 0.8])) is None
    # after a pause the same distance is possible: 3 m/s x 0.5 s
    assert check.refusal(palm(2 / 30 + 0.5, [0.21, 0.5, 0.8])) is None


def test_the_orientation_is_checked_only_when_claimed(check):
    zero = np.zeros(4)
    assert check.refusal(palm(0.0, [0, 0, 0.8], orientation=zero, orientation_confidence=0.4)) is None
    assert check.refusal(palm(0.1, [0, 0, 0.8], orientation=zero, orientation_confidence=0.5)) == \
        "hand quaternion norm 0.00: observation refused"
    unit = np.array([0.5, 0.5, 0.5, 0.5])
    assert check.refusal(palm(0.2, [0, 0, 0.8], orientation=unit * 1.04, orientation_confidence=1.0)) is None
    assert check.refusal(palm(0.3, [0, 0, 0.8], orientation=unit * 1.06, orientation_confidence=1.0)) == \
        "hand quaternion norm 1.06: observation refused"


@pytest.mark.parametrize("position, allowed", [
    ([0.0, 0.0, 0.19], False), ([0.0, 0.0, 0.21], True), ([0.0, 0.0, 4.9], True), ([0.0, 0.0, 5.1], False),
    ([np.tan(0.79), 0.0, 1.0], True), ([np.tan(0.81), 0.0, 1.0], False),      # 0.8 rad horizontally
    ([0.0, -np.tan(0.64), 1.0], True), ([0.0, -np.tan(0.66), 1.0], False),    # 0.65 rad vertically
])
def test_range_and_field_of_view(check, position, allowed):
    assert (check.refusal(palm(0.0, position)) is None) == allowed


def test_the_period_is_the_median_arrival_interval_within_floor_and_ceiling():
    timing = HandInputTiming((0.01, 0.1), gap_periods=1.25, lost_periods=6.0)
    assert timing.period == 0.1                      # nothing measured yet: the ceiling
    arrivals = np.cumsum([0.0, 0.033, 0.030, 0.036, 0.2, 0.033, 0.034])   # one 200 ms hiccup
    for a in arrivals:
        timing.arrived(a, a - 0.02)
    assert timing.period == pytest.approx(0.0335)    # median of 0.030, 0.033, 0.033, 0.034, 0.036, 0.2
    assert timing.lost_after == pytest.approx(6 * 0.0335)
    # the intervals vary: the gap is their 90th percentile, 0.036 + 0.5 x (0.2 - 0.036), not 1.25 x 33.5 ms
    assert timing.gap_after == pytest.approx(0.118)
    regular = HandInputTiming((0.01, 0.1), 1.25, 6.0)
    for k in range(10):
        regular.arrived(k / 30, k / 30)
    assert regular.gap_after == pytest.approx(1.25 / 30)
    fast = HandInputTiming((0.01, 0.1), 1.25, 6.0)
    for k in range(10):
        fast.arrived(k * 0.002, k * 0.002)          # 500 Hz: the floor
    assert fast.period == 0.01


def test_lateness_is_measured_against_the_usual_latency_whatever_the_clock_offset():
    timing = HandInputTiming((0.01, 0.1), 1.25, 6.0)
    offset = -3.7                                    # the camera host's clock is 3.7 s ahead
    for k in range(10):
        assert timing.arrived(k / 30 + 0.02, k / 30 - offset) == pytest.approx(0.0)
    assert timing.arrived(10 / 30 + 0.32, 10 / 30 - offset) == pytest.approx(0.3)   # 300 ms more than usual
