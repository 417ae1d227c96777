# One detection of the user's hand in one depth frame (published by hand_detector).
# header.frame_id is the camera's optical frame (REP 103: x right, y down, z forward);
# header.stamp is the stamp of the depth image the detection came from.
std_msgs/Header header
bool present                     # a hand was found in this frame
geometry_msgs/Pose palm          # palm centre [m] and orientation in header.frame_id
                                 # (orientation: z = palm normal towards the camera, x = towards the fingers)
float32 orientation_confidence   # [0..1]; 0 = orientation unknown, use the position only
uint16 u                         # palm centre column [px]
uint16 v                         # palm centre row [px]
bool open                        # true = open hand, false = closed fist
float32 open_confidence          # [0..1] confidence of the open/closed decision
float32 confidence               # [0..1] confidence that this is a hand at all
