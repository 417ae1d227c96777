# Overrides for the `make demo` session (launch/demo.launch), on top of each node's own YAML under config/.
# The session: the synthetic person engages, moves the hand along x, y, z, makes a fist and opens it, then
# reaches down to the cube, grasps it with a fist, lifts it and lets it go.
hw_interface:
  pybullet:
    # [rad] start with the gripper pointing down, 0.11 m above the cube at (0.25, -0.45) m
    initial_position: [4.0853, 3.9679, 1.6885, 6.0144, 1.0070, 3.8165]
synthetic_camera:
  routine:
    start: [0.0, -0.10, 0.7]     # [m] palm while holding still (optical frame: 10 cm above the image centre, so
                                 # that the reach down keeps the whole hand in view)
    amplitude: 0.06              # [m] x, y, z excursions (tool: x motion_scale)
    pick_offset: [0.0, 0.27, 0.0]  # [m] palm down 27 cm -> tool down 13.5 cm, fingers round the cube
    lift_height: 0.30            # [m] palm up 30 cm -> tool and cube up 15 cm
    loop: false
