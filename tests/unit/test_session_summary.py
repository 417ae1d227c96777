"""The session summary the demo prints: figures from hand-made streams with known answers."""
import numpy as np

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
