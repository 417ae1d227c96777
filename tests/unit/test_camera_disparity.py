"""Kinect raw disparity <-> depth against OpenKinect's published calibration, worked out by hand."""
import numpy as np

from jaco_hand_teleop.camera.disparity import RAW_INVALID, disparity_lut, disparity_to_mm, mm_to_disparity


def test_known_values_of_the_calibration():
    # depth = 1 / (-0.0030711016 raw + 3.3309495161) m
    np.testing.assert_array_equal(disparity_to_mm(np.array([0, 600, 1000])), [300, 672, 3848])


def test_no_reading_values():
    # 2047 is the Kinect's "no reading"; past raw ~1084.6 the formula's depth turns negative
    np.testing.assert_array_equal(disparity_to_mm(np.array([2047, 1080, 1090, 1500])), [0, 0, 0, 0])
    np.testing.assert_array_equal(mm_to_disparity(np.array([0, 100000])), [RAW_INVALID, RAW_INVALID])


def test_round_trip_through_millimetres():
    raw = np.arange(0, 1080)
    mm = disparity_to_mm(raw)
    back = mm_to_disparity(mm)
    far = mm >= 570          # one count is more than a millimetre: exact
    np.testing.assert_array_equal(back[far], raw[far])
    near = ~far & (back != 2047)
    assert np.abs(disparity_to_mm(back[near]).astype(int) - mm[near]).max() <= 1
    assert (back[mm >= 301] != 2047).all()


def test_depth_step_grows_with_distance_squared():
    # d(depth)/d(raw) = 0.0030711 depth^2: 1.50 mm at 0.7 m, 27.6 mm at 3 m
    for depth_m, step_mm in ((0.7, 1.505), (3.0, 27.64)):
        raw = int(mm_to_disparity(np.array([depth_m * 1000.0]))[0])
        step = float(disparity_to_mm(np.array([raw + 1]))[0]) - float(disparity_to_mm(np.array([raw]))[0])
        assert abs(step - step_mm) <= 1.0


def test_lut_limits_the_range():
    lut = disparity_lut(0.4, 4.0)
    mm = lut[np.arange(2048)]
    valid = mm > 0
    assert mm[valid].min() >= 400 and mm[valid].max() <= 4000
    assert lut[mm_to_disparity(np.array([350]))[0]] == 0 and lut[mm_to_disparity(np.array([500]))[0]] > 0
