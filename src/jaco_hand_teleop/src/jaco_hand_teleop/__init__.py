"""jaco_hand_teleop Python package."""
