"""The camera-mount fit recovers a known camera pose from point pairs (exactly without noise, to the noise level
with it), refuses degenerate point sets, and the calibration's joint configurations spread the tool in 3-D."""
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from control_arms import JACO_HOME, jaco_chain
from jaco_hand_teleop.control.camera_mount_fit import calibration_configurations, fit_camera_pose


def _known_pose():
    pose = np.eye(4)
    pose[:3, :3] = Rotation.from_euler("xyz", [-1.9, 0.1, -1.2]).as_matrix()
    pose[:3, 3] = [0.1, 0.55, 0.45]
    return pose


def _camera_points(pose, base_points):
    return (np.linalg.inv(pose) @ np.c_[base_points, np.ones(len(base_points))].T).T[:, :3]


def test_exact_pairs_give_the_pose_back():
    base = np.random.default_rng(1).uniform([0.1, -0.5, 0.0], [0.5, 0.0, 0.5], (6, 3))
    fit = fit_camera_pose(_camera_points(_known_pose(), base), base)
    np.testing.assert_allclose(fit.pose, _known_pose(), atol=1e-9)
    assert fit.rms < 1e-9


def test_noisy_pairs_give_the_pose_to_the_noise_level_and_say_how_well():
    rng = np.random.default_rng(2)
    errors_mm, angles_deg, rms_mm = [], [], []
    for _ in range(200):
        base = rng.uniform([0.1, -0.5, 0.0], [0.5, 0.0, 0.5], (7, 3))
        cam = _camera_points(_known_pose(), base) + rng.normal(0.0, 0.003, (7, 3))   # 3 mm per axis
        fit = fit_camera_pose(cam, base)
        errors_mm.append(1e3 * np.linalg.norm(fit.pose[:3, 3] - _known_pose()[:3, 3]))
        relative = fit.pose[:3, :3].T @ _known_pose()[:3, :3]
        angles_deg.append(np.degrees(np.linalg.norm(Rotation.from_matrix(relative).as_rotvec())))
        rms_mm.append(1e3 * fit.rms)
    # camera 0.5-0.8 m from the points: 3 mm noise on 7 points gives about a centimetre and a degree
    assert np.median(errors_mm) < 10 and np.median(angles_deg) < 1.0
    assert 2.0 < np.median(rms_mm) < 6.0   # the residual reports the noise (sqrt(3) x 3 mm less the fit's dof)


def test_degenerate_point_sets_are_refused():
    line = np.c_[np.linspace(0, 0.4, 5), np.zeros(5), np.zeros(5)]
    with pytest.raises(ValueError, match="line"):
        fit_camera_pose(line, line)
    with pytest.raises(ValueError, match="at least 4"):
        fit_camera_pose(line[:3], line[:3])


def test_a_mirror_image_is_not_a_camera_pose():
    base = np.random.default_rng(3).uniform(-0.3, 0.3, (6, 3))
    fit = fit_camera_pose(base * [1, 1, -1], base)   # best fit with a reflection; a rotation is required
    assert np.linalg.det(fit.pose[:3, :3]) == pytest.approx(1.0)
    assert fit.rms > 0.01


def test_configurations_spread_the_jaco_tool_in_three_dimensions_and_stay_in_limits():
    chain = jaco_chain()
    qs = calibration_configurations(JACO_HOME, chain.lower, chain.upper, step=0.3, margin=0.05)
    assert qs.shape == (7, chain.dof)
    assert np.all(qs >= np.asarray(chain.lower) + 0.05 - 1e-12) and np.all(qs <= np.asarray(chain.upper) - 0.05 + 1e-12)
    tools = np.array([chain.fk(q)[:3, 3] for q in qs])
    spread = np.linalg.svd(tools - tools.mean(axis=0), compute_uv=False) / np.sqrt(len(tools))
    assert spread[2] > 0.02   # [m] not coplanar: a volume
