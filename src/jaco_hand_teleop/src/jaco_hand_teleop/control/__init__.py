"""The regulator's pure pieces (no rospy): filters, controllers, velocity IK, limits, engage logic and the step."""
