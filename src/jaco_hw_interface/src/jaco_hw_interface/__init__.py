"""jaco_hw_interface Python package."""
