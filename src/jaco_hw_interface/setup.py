"""Installs the jaco_hw_interface Python package (catkin_python_setup)."""
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["jaco_hw_interface"], package_dir={"": "src"}))
