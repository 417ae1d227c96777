"""The scenes the camera integration tests write into a fakenect dump and compare the kinect node's output with
(shared by camera_kinect_dump.py and camera_kinect_check.py so both render exactly the same frames)."""
import numpy as np

from jaco_hand_teleop.camera.hand_scene import HandPose, Scene
from jaco_hand_teleop.camera.renderer import render_scene

SCENES = (Scene(hand=HandPose(position=(0.0, 0.0, 0.7), openness=1.0)),
          Scene(hand=HandPose(position=(0.1, -0.05, 0.8), openness=0.0)),
          Scene(hand=None))
RATE_HZ = 30.0        # [Hz] frame rate recorded in the dump
FRAMES = 90           # frames in the dump (3 s): the scenes in turn, each for FRAMES_PER_SCENE frames
FRAMES_PER_SCENE = 10


def reference_frames():
    """(depth [mm], RGB) of each scene, rendered with a fixed noise seed."""
    frames = [render_scene(scene, rng=np.random.default_rng(i)) for i, scene in enumerate(SCENES)]
    return [(f.depth_mm, f.rgb) for f in frames]


def scene_of_frame(i: int) -> int:
    """Which scene the i-th frame of the dump shows."""
    return (i // FRAMES_PER_SCENE) % len(SCENES)
