"""The session summary the demo prints: figures from hand-made streams with known answers."""
import numpy as np

from jaco_hand_teleop.control.hand_input_timing import HandInputTiming
from jaco_hand_teleop.hand_observation import HandObservation
from jaco_hand_teleop.session_summary import SessionRecorder, format_summary


def hand(stamp, xyz, is_open=True, present=True):
    return HandObservation(stamp=stamp, present=present, position=np.array(xyz, float), is_open=is_open)


def test_detector_figures_against_truth():
    rec = SessionRecorder()
    for i in range(10):
        rec.truth[i] = hand(i, [0, 0, 0.7], is_open=i < 5)
    rec.truth[10] = HandObservation.absent(10)
    for i in range(8):                                   # two frames missed; errors 0..7 mm along x
        rec.detections[i] = hand(i, [0.001 * i, 0, 0.7], is_open=i < 4)   # frame 4 wrongly closed
    rec.detections[10] = hand(10, [0, 0, 0.7])           # a hand in a frame without one
    s = rec.summary(0.0, 1.0)
    assert (s.frames_truth, s.frames_detected, s.false_detections) == (10, 8, 1)
    assert abs(s.palm_error_median - 0.0035) < 1e-12
    assert abs(s.open_agreement - 7 / 8) < 1e-12


def test_states_fold_short_dropouts_but_keep_real_losses():
    rec = SessionRecorder()
    for t, state in [(0, "idle"), (1, "engaging"), (1.5, "tracking"), (3.0, "hand_lost"), (3.1, "tracking"),
                     (5.0, "hand_lost"), (7.0, "engaging")]:
        rec.add_state(t, state)
    s = rec.summary(0.0, 8.0)
    assert s.states == ((0, "idle"), (1, "engaging"), (1.5, "tracking"), (5.0, "hand_lost"), (7.0, "engaging"))
    assert s.dropouts == 1 and s.engaged


def test_tracking_error_tool_travel_gripper_and_lift():
    rec = SessionRecorder()
    rec.add_state(0.0, "tracking")
    for i in range(11):                                  # tool moves 0.1 m along x, target 2 mm ahead of it
        t = 0.1 * i
        rec.tool.append((t, np.array([0.01 * i, 0.0, 0.2])))
        rec.targets.append((t, np.array([0.01 * i + 0.002, 0.0, 0.2])))
    rec.add_gripper(0.0, 0.0)
    rec.add_gripper(0.5, 1.0)
    rec.add_gripper(0.6, 1.0)                            # unchanged: not a switch
    rec.object_heights.extend([0.025, 0.025, 0.09, 0.16, 0.14])
    s = rec.summary(0.0, 1.0)
    assert abs(s.tool_travel - 0.1) < 1e-12
    assert abs(s.tracking_error_median - 0.002) < 1e-12 and abs(s.tracking_error_max - 0.002) < 1e-12
    assert [(t, g) for t, g, _ in s.gripper_switches] == [(0.0, 0.0), (0.5, 1.0)]
    assert s.gripper_switches[1][2] == (0.05, 0.0, 0.2)  # where the tool was when it closed
    assert abs(s.object_rise - 0.135) < 1e-12 and s.picked_up
    text = "\n".join(format_summary(s))
    assert "picked up" in text and "closed at 0.5 s" in text


def test_an_object_that_barely_moved_was_not_picked_up():
    rec = SessionRecorder()
    rec.object_heights.extend([0.025, 0.06, 0.03])
    assert not rec.summary(0.0, 1.0).picked_up


def test_hand_losses_are_counted_beside_the_real_ones():
    """30 Hz frames for 4.5 s: the hand shown from 0.5 s, undetected for 0.3 s from 0.6 s (before engagement: no
    loss), for 0.3 s from 1.5 s (longer than 6 periods, 0.2 s) and for 0.1 s from 2.5 s (shorter), gone from 3.5 s;
    the regulator lost it twice."""
    rec, period = SessionRecorder(), 1.0 / 30.0
    for i in range(135):
        t = i * period
        shown = 0.5 <= t < 3.5
        rec.truth[round(t * 1e9)] = hand(t, [0, 0, 0.7]) if shown else HandObservation.absent(t)
        detected = shown and not (0.6 <= t < 0.9) and not (1.5 <= t < 1.8) and not (2.5 <= t < 2.6)
        rec.hand_arrivals.append((t + 0.02, detected))   # each arrives 20 ms after its stamp
    for t, state in [(0.0, "idle"), (0.55, "engaging"), (1.0, "tracking"), (1.72, "hand_lost"), (1.85, "tracking"),
                     (3.72, "hand_lost")]:
        rec.add_state(t, state)
    s = rec.summary(0.0, 4.5, HandInputTiming((0.01, 0.1), 1.25, 6.0))   # the loss timeout: 6 periods
    assert np.allclose(s.loss_timeouts, (0.2, 0.2))   # the period measured on the arrivals before the first hand
    assert (s.hand_losses, s.hand_left, s.hand_unseen) == (2, 1, 1)
    assert "hand losses: 2 (real: the hand left the view 1 x, unseen longer than the loss timeout (200 ms) 1 x)" \
        in format_summary(s)
    assert rec.summary(0.0, 4.5).hand_unseen == 0   # without the regulator's setting: not counted
