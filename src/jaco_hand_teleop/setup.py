"""Installs the jaco_hand_teleop Python package (catkin_python_setup)."""
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

PACKAGES = ["jaco_hand_teleop", "jaco_hand_teleop.camera", "jaco_hand_teleop.control", "jaco_hand_teleop.detection"]

setup(**generate_distutils_setup(packages=PACKAGES, package_dir={"": "src"},
                                 package_data={"jaco_hand_teleop.detection": ["models/*.npz"]}))
