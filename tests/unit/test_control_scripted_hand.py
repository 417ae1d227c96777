"""The scripted hand routine: phase order, smooth out-and-back moves, fist, absent phases."""
import numpy as np

from jaco_hand_teleop.config_loading import load_config
from jaco_hand_teleop.control.scripted_hand_routine import ScriptedHandConfig, routine_duration, scripted_hand

CFG = load_config(ScriptedHandConfig, {"absent_time": 1.0, "hold_time": 1.0, "move_time": 2.0, "fist_time": 1.0})


def test_routine_phases_in_order():
    names = [scripted_hand(t, t, CFG)[0] for t in np.arange(0.0, routine_duration(CFG), 0.05)]
    order = [n for i, n in enumerate(names) if i == 0 or names[i - 1] != n]
    assert order == ["absent", "hold", "x", "y", "z", "fist", "open", "leave"]
    assert routine_duration(CFG) == 1 + 1 + 3 * 2 + 2 * 1 + 1


def test_moves_go_out_and_back_along_one_axis_at_rest_at_both_ends():
    start = np.array(CFG.start)
    for axis, t0 in enumerate((2.0, 4.0, 6.0)):
        mid = scripted_hand(t0 + 1.0, 0.0, CFG)[1].position
        expected = start.copy()
        expected[axis] += CFG.amplitude
        np.testing.assert_allclose(mid, expected, atol=1e-12)
        edge = scripted_hand(t0 + 1e-4, 0.0, CFG)[1].position
        assert np.linalg.norm(edge - start) < 1e-6            # (1 - cos)/2: zero slope at the start


def test_fist_absent_and_stamp():
    _, fist = scripted_hand(8.5, 123.0, CFG)
    assert fist.present and not fist.is_open and fist.stamp == 123.0
    assert not scripted_hand(0.5, 0.5, CFG)[1].present
    assert scripted_hand(routine_duration(CFG) + 0.5, 0.0, CFG)[0] == "absent"   # loops


def test_pick_phases_reach_settle_grasp_lift_release():
    cfg = load_config(ScriptedHandConfig, {"absent_time": 1.0, "hold_time": 1.0, "move_time": 2.0, "fist_time": 1.0,
                                           "pick_offset": [0.0, 0.2, -0.1], "lift_height": 0.3})
    assert routine_duration(cfg) == routine_duration(CFG) + 2 * 2 + 2 * 1 + 1
    start, pick = np.array(cfg.start), np.array(cfg.start) + [0.0, 0.2, -0.1]
    t0 = 1 + 1 + 3 * 2 + 2 * 1           # after absent, hold, x, y, z, fist, open
    # reach [0, 2), settle [2, 3), grasp [3, 4), lift [4, 6), release [6, 7) after t0
    phase = {t: scripted_hand(t0 + t, 0.0, cfg) for t in (1.0, 2.5, 3.5, 5.0, 6.5)}
    assert [n for n, _ in phase.values()] == ["reach", "settle", "grasp", "lift", "release"]
    opened = [o.is_open for _, o in phase.values()]
    assert opened == [True, True, False, False, True]
    np.testing.assert_allclose(phase[1.0][1].position, start + 0.5 * (pick - start), atol=1e-12)   # half-way
    np.testing.assert_allclose(phase[2.5][1].position, pick, atol=1e-12)
    np.testing.assert_allclose(phase[3.5][1].position, pick, atol=1e-12)
    np.testing.assert_allclose(phase[5.0][1].position, pick - [0.0, 0.15, 0.0], atol=1e-12)          # half-way up
    np.testing.assert_allclose(phase[6.5][1].position, pick - [0.0, 0.3, 0.0], atol=1e-12)
