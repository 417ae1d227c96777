"""Pinhole projection against hand-computed pixels."""
import numpy as np
import pytest

from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH, CameraIntrinsics


def test_projection_by_hand():
    # (0.1, -0.05, 0.5) m: u = 580 * 0.2 + 319.5 = 435.5, v = 580 * -0.1 + 239.5 = 181.5
    np.testing.assert_allclose(KINECT_V1_DEPTH.project([0.1, -0.05, 0.5]), [435.5, 181.5])
    np.testing.assert_allclose(KINECT_V1_DEPTH.back_project(435.5, 181.5, 0.5), [0.1, -0.05, 0.5])


def test_k_matrix():
    np.testing.assert_array_equal(KINECT_V1_DEPTH.k_matrix, [[580, 0, 319.5], [0, 580, 239.5], [0, 0, 1]])


def test_invalid_intrinsics_raise():
    with pytest.raises(ValueError, match="focal"):
        CameraIntrinsics(640, 480, 0.0, 580.0, 320, 240)
    with pytest.raises(ValueError, match="size"):
        CameraIntrinsics(0, 480, 580.0, 580.0, 320, 240)
