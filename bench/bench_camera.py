#!/usr/bin/env python3
"""Render time of the synthetic Kinect at 640x480: median and p99 per frame on a fixed set of random scenes.

Rows: the renderer as the synthetic_camera node uses it (depth with the Kinect noise model + RGB), the same on
one scene over and over (its geometry cached, only the noise drawn anew), depth only,
and depth without noise; beside two baselines measured in the same run on the first 20 of the same scenes: the
same ray casting without its speed-ups (every primitive cast over the whole frame, the room re-cast every frame,
shadow and edge holes over the whole frame), and PyBullet's CPU renderer (ER_TINY_RENDERER) drawing the same
primitives (depth and RGB, no noise; its ellipsoids as spheres, the forearm as a capsule)."""
import time

import cv2
import numpy as np
import pybullet

from jaco_hand_teleop.camera import renderer
from jaco_hand_teleop.camera.hand_scene import body_primitives, random_scene
from jaco_hand_teleop.camera.intrinsics import KINECT_V1_DEPTH
from jaco_hand_teleop.camera.kinect_noise import apply_kinect_noise
from jaco_hand_teleop.camera.primitives import Capsule, Ellipsoid, EllipticFrustum
from jaco_hand_teleop.camera.ray_casting import RayGrid, draw

K = KINECT_V1_DEPTH


class WholeFrameGrid(RayGrid):
    """Casts every primitive over every pixel (no bounding-box windows)."""

    def window(self, prim):
        return slice(0, K.height), slice(0, K.width)


def render_without_speedups(scene, grid, rng):
    room = renderer._room.__wrapped__(K, scene.room, scene.wall_distance, scene.floor_height, scene.side_wall_x,
                                      scene.furniture_boxes if scene.furniture else ())
    inv, labels = room.inverse_depth.copy(), room.labels.copy()
    for prim in body_primitives(scene):
        draw(grid, prim, inv, labels)
    return apply_kinect_noise(inv, K.fx, rng)


def pybullet_renderer():
    client = pybullet.connect(pybullet.DIRECT)
    fov = np.degrees(2 * np.arctan(K.height / 2 / K.fy))
    view = pybullet.computeViewMatrix([0, 0, 0], [0, 0, 1], [0, -1, 0], physicsClientId=client)
    proj = pybullet.computeProjectionMatrixFOV(fov, K.width / K.height, 0.1, 10.0, physicsClientId=client)

    def render(scene):
        pybullet.resetSimulation(physicsClientId=client)
        for prim in body_primitives(scene):
            if isinstance(prim, EllipticFrustum):   # the forearm: a capsule of its mean half-width and -thickness
                prim = Capsule(prim.p0, prim.p1, float(np.mean(prim.semi_axes)) * (1 + prim.taper) / 2, prim.part)
            if isinstance(prim, Capsule):
                p0, p1 = np.asarray(prim.p0), np.asarray(prim.p1)
                length = float(np.linalg.norm(p1 - p0))
                axis = (p1 - p0) / max(length, 1e-9)
                quat = pybullet.getQuaternionFromAxisAngle(np.cross([0, 0, 1], axis) + [1e-9, 0, 0],
                                                           float(np.arccos(np.clip(axis[2], -1, 1))))
                shape = pybullet.createVisualShape(pybullet.GEOM_CAPSULE, radius=prim.radius, length=length,
                                                   physicsClientId=client)
                pybullet.createMultiBody(0, -1, shape, ((p0 + p1) / 2).tolist(), quat, physicsClientId=client)
            elif isinstance(prim, Ellipsoid):
                shape = pybullet.createVisualShape(pybullet.GEOM_SPHERE, radius=float(prim.semi_axes.max()),
                                                   physicsClientId=client)
                pybullet.createMultiBody(0, -1, shape, prim.centre.tolist(), physicsClientId=client)
        for box in scene.furniture_boxes:
            shape = pybullet.createVisualShape(pybullet.GEOM_BOX, halfExtents=box.half_size, physicsClientId=client)
            pybullet.createMultiBody(0, -1, shape, box.centre, physicsClientId=client)
        pybullet.getCameraImage(K.width, K.height, view, proj, renderer=pybullet.ER_TINY_RENDERER,
                                physicsClientId=client)
    return render


def timed(fn, items):
    """Median and p99 of the wall time and the median CPU time of ``fn`` over ``items`` [ms]."""
    wall, cpu = [], []
    for item in items:
        w0, c0 = time.perf_counter(), time.process_time()
        fn(item)
        wall.append(time.perf_counter() - w0)
        cpu.append(time.process_time() - c0)
    wall_ms, cpu_ms = 1e3 * np.array(wall), 1e3 * np.array(cpu)
    return np.median(wall_ms), np.percentile(wall_ms, 99), np.median(cpu_ms)


def main():
    cv2.setNumThreads(1)                                         # one core, as the node gets on a busy machine
    rng = np.random.default_rng(0)
    scenes = [random_scene(rng) for _ in range(200)]
    renderer.render_scene(scenes[0], rng=rng)                    # fills the caches (as after a node's first frame)
    rows = [
        ("synthetic camera: depth + noise + RGB", lambda s: renderer.render_scene(s, rng=rng), scenes),
        ("same, the scene repeated (a still hand)", lambda s: renderer.render_scene(s, rng=rng),
         [scenes[1]] * len(scenes)),
        ("depth + noise, no RGB", lambda s: renderer.render_scene(s, rng=rng, with_rgb=False), scenes),
        ("depth, no noise, no RGB", lambda s: renderer.render_scene(s, noise=False, with_rgb=False), scenes),
        ("baseline: same casting, no windows/caches", lambda s, g=WholeFrameGrid(K): render_without_speedups(
            s, g, rng), scenes[:20]),
        ("baseline: PyBullet ER_TINY_RENDERER", pybullet_renderer(), scenes[:20]),
    ]
    print(f"render time per 640x480 frame, {len(scenes)} random scenes (baselines: the first 20)")
    print("(wall time, and CPU time: the machine may be shared; CPU time is what the render itself costs)")
    print(f"{'':45s} {'median ms':>10s} {'p99 ms':>8s} {'CPU median ms':>14s}")
    for name, fn, items in rows:
        med, p99, cpu = timed(fn, items)
        print(f"{name:45s} {med:10.1f} {p99:8.1f} {cpu:14.1f}")


if __name__ == "__main__":
    main()
