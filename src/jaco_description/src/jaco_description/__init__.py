"""jaco_description Python package."""
