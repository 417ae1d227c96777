"""The top-level launch files parse and compose the intended nodes (roslaunch's own loader, no master)."""
import os
import sys

import pytest
import roslaunch.config
from roslaunch.core import RLException

from jaco_description.model_paths import urdf_path

LAUNCH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "launch")


def _load(name, *args, monkeypatch):
    monkeypatch.setattr(sys, "argv", ["roslaunch", *args])
    return roslaunch.config.load_config_default([os.path.join(LAUNCH, name)], None, verbose=False)


def test_teleop_defaults_to_the_real_kinect_and_jaco_and_one_arm_model(monkeypatch):
    cfg = _load("teleop.launch", "variant:=jaco_v1", monkeypatch=monkeypatch)
    assert {n.name for n in cfg.nodes} == {"kinect", "camera_mount", "hand_detector", "regulator", "hw_interface",
                                           "robot_state_publisher"}
    assert cfg.params["/camera_mount/optical_frames"].value == ["camera_depth_optical_frame"]
    assert cfg.params["/hw_interface/type"].value == "kinova"
    assert cfg.params["/regulator/urdf"].value == "robot_description"  # the arm tf shows, the one it drives
    assert cfg.params["/hw_interface/urdf_path"].value.endswith("jaco_v1.urdf")
    with open(urdf_path("jaco_v1")) as f:
        assert cfg.params["/robot_description"].value == f.read()


def test_teleop_in_simulation_and_the_demo_on_top_of_it(monkeypatch):
    sim = _load("teleop.launch", "camera:=synthetic_camera", "arm:=pybullet", monkeypatch=monkeypatch)
    assert {n.name for n in sim.nodes} >= {"synthetic_camera", "hw_interface"}
    assert sim.params["/hw_interface/type"].value == "pybullet"
    assert "hand_detector" in {n.name for n in sim.nodes}
    assert sim.params["/synthetic_camera/detect_in_process"].value is False
    in_camera = _load("teleop.launch", "camera:=synthetic_camera", "arm:=pybullet", "detector:=in_camera",
                      monkeypatch=monkeypatch)   # the camera node detects: no hand_detector, its parameters there
    assert {n.name for n in in_camera.nodes} == {n.name for n in sim.nodes} - {"hand_detector"}
    assert in_camera.params["/synthetic_camera/detect_in_process"].value is True
    assert "/synthetic_camera/hand_detector/max_range" in in_camera.params
    demo = _load("demo.launch", monkeypatch=monkeypatch)
    assert {n.name for n in demo.nodes} == {n.name for n in in_camera.nodes} | {"session_report"}
    assert demo.params["/use_sim_time"].value is True


def test_an_unknown_camera_names_the_missing_launch_file(monkeypatch):
    with pytest.raises(RLException, match="no_such_camera.launch"):
        _load("teleop.launch", "camera:=no_such_camera", monkeypatch=monkeypatch)


def _remaps(cfg, node):
    return dict(next(n for n in cfg.nodes if n.name == node).remap_args)


def test_an_external_camera_passes_its_topics_through_and_publishes_no_frames(monkeypatch):
    cfg = _load("teleop.launch", "camera:=external", "depth:=/cam2/aligned_depth", "camera_info:=/cam2/info",
                "rgb:=/cam2/color", monkeypatch=monkeypatch)
    names = {n.name for n in cfg.nodes}
    assert "camera_mount" not in names and not names & {"kinect", "synthetic_camera", "realsense"}
    assert _remaps(cfg, "hand_detector") == {"/camera/depth/image_raw": "/cam2/aligned_depth",
                                              "/camera/depth/camera_info": "/cam2/info",
                                              "/camera/rgb/image_raw": "/cam2/color"}
    mounted = _load("teleop.launch", "camera:=external", "mount:=true", monkeypatch=monkeypatch)
    assert "camera_mount" in {n.name for n in mounted.nodes}
    assert mounted.params["/camera_mount/optical_frames"].value == []   # the driver has its own optical frames


def test_the_project_cameras_publish_their_mount_with_their_optical_frame(monkeypatch):
    for camera, frame in (("synthetic_camera", "camera_depth_optical_frame"),
                          ("realsense", "camera_color_optical_frame")):
        cfg = _load("teleop.launch", f"camera:={camera}", "arm:=pybullet", monkeypatch=monkeypatch)
        assert {camera, "camera_mount"} <= {n.name for n in cfg.nodes}
        assert cfg.params["/camera_mount/optical_frames"].value == [frame]


def test_the_mount_calibration_runs_camera_detector_and_arm_but_no_regulator(monkeypatch):
    cfg = _load("calibrate_camera_mount.launch", "camera:=realsense", "arm:=pybullet", monkeypatch=monkeypatch)
    names = {n.name for n in cfg.nodes}
    assert {"calibrate_camera_mount", "realsense", "camera_mount", "hand_detector", "hw_interface"} <= names
    assert "regulator" not in names   # it would engage on the palm held at the gripper and move the arm
