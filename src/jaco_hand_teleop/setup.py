"""Installs the jaco_hand_teleop Python package (catkin_python_setup)."""
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["jaco_hand_teleop"], package_dir={"": "src"}))
