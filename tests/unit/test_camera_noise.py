"""Kinect sensor model on analytic scenes: quantisation, range limits, projector shadow and edge holes."""
import numpy as np

from jaco_hand_teleop.camera.kinect_noise import BASELINE, KinectNoise, apply_kinect_noise

FX = 580.0
QUIET = KinectNoise(disparity_sigma=0.0, edge_hole_probability=0.0, projector_shadow=False)


def _flat(depth_m, shape=(48, 64)):
    return np.full(shape, 1.0 / depth_m, np.float32)


def test_quantisation_step_grows_with_distance():
    rng = np.random.default_rng(0)
    for depth_m, step_mm in ((0.7, 1.5), (3.0, 27.6)):   # 0.0030711 z^2 per raw count
        ramp = np.linspace(1.0 / (depth_m - 0.05), 1.0 / (depth_m + 0.05), 4000, dtype=np.float32)[None, :]
        levels = np.unique(apply_kinect_noise(ramp, FX, rng, QUIET))
        assert abs(np.median(np.diff(levels.astype(float))) - step_mm) < 1.0


def test_no_reading_outside_range_and_for_nothing():
    rng = np.random.default_rng(0)
    for depth_m in (0.3, 0.39, 4.3, 8.0):
        assert not apply_kinect_noise(_flat(depth_m), FX, rng).any()
    assert not apply_kinect_noise(np.zeros((8, 8), np.float32), FX, rng).any()
    assert (apply_kinect_noise(_flat(0.45), FX, rng) > 0).mean() > 0.99


def test_noise_is_a_fraction_of_a_count():
    depth = apply_kinect_noise(_flat(1.0), FX, np.random.default_rng(1), KinectNoise(disparity_sigma=0.3))
    assert abs(np.mean(depth) - 1000.0) < 1.0
    assert 0.3 < np.std(depth) < 3.1 * 0.3 + 1.0   # 0.3 counts x 3.07 mm/count at 1 m, plus rounding


def test_projector_shadow_left_of_a_near_box():
    # a box at 1 m covering columns 300..399 in front of a wall at 3 m: the projector, 7.5 cm to the right,
    # leaves a band of 580 * 0.075 * (1/1 - 1/3) = 29 px on the wall just left of the box unlit
    inv = np.full((20, 640), 1.0 / 3.0, np.float32)
    inv[:, 300:400] = 1.0
    depth = apply_kinect_noise(inv, FX, np.random.default_rng(0), KinectNoise(disparity_sigma=0.0,
                                                                              edge_hole_probability=0.0))
    holes = np.nonzero(depth[10] == 0)[0]
    expected = FX * BASELINE * (1.0 - 1.0 / 3.0)
    assert holes.max() == 299 and abs(holes.size - expected) <= 1.5
    assert (depth[:, 400:] > 0).all() and (depth[:, 300:400] > 0).all()


def test_holes_concentrate_at_depth_edges():
    inv = np.full((200, 200), 1.0 / 2.0, np.float32)
    inv[50:150, 50:150] = 1.0 / 0.8
    model = KinectNoise(projector_shadow=False, edge_hole_probability=0.5)
    depth = apply_kinect_noise(inv, FX, np.random.default_rng(0), model)
    edge = np.zeros(inv.shape, bool)
    edge[49:151, 49:151] = True
    edge[51:149, 51:149] = False
    assert 0.3 < (depth[edge] == 0).mean() < 0.7
    assert (depth[~edge] == 0).mean() < 0.001
