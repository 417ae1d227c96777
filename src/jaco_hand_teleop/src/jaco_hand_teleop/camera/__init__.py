"""Depth cameras: the synthetic Kinect (scene, renderer, noise, scripted routine) and the Kinect v1 driver core."""
