"""pose_error's rotation part against scipy's rotation vectors (an independent implementation), small angles and
half turns included."""
import numpy as np
from scipy.spatial.transform import Rotation

from jaco_hand_teleop.control.pose_error import pose_error, rotation_vector


def test_rotation_vector_matches_scipy_everywhere():
    rng = np.random.default_rng(7)
    for k in range(3000):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        angle = [rng.uniform(0, np.pi), 10 ** rng.uniform(-9, -2), np.pi - 10 ** rng.uniform(-9, -1)][k % 3]
        matrix = Rotation.from_rotvec(axis * angle).as_matrix()
        ours, reference = rotation_vector(matrix), Rotation.from_matrix(matrix).as_rotvec()
        if angle > np.pi - 1e-6:          # at a half turn +axis and -axis are the same rotation
            assert min(np.linalg.norm(ours - reference), np.linalg.norm(ours + reference)) < 1e-6
        else:
            assert np.linalg.norm(ours - reference) < 1e-9 * max(1.0, angle) + 1e-12


def test_pose_error_is_position_difference_and_rotation_taking_current_to_target():
    current, target = np.eye(4), np.eye(4)
    current[:3, :3] = Rotation.from_rotvec([0.1, -0.2, 0.3]).as_matrix()
    current[:3, 3] = [0.1, 0.2, 0.3]
    target[:3, :3] = Rotation.from_rotvec([-0.4, 0.1, 0.2]).as_matrix()
    target[:3, 3] = [0.0, 0.5, -0.1]
    error = pose_error(target, current)
    np.testing.assert_allclose(error[:3], [-0.1, 0.3, -0.4], atol=1e-15)
    turned = Rotation.from_rotvec(error[3:]).as_matrix() @ current[:3, :3]
    np.testing.assert_allclose(turned, target[:3, :3], atol=1e-12)
