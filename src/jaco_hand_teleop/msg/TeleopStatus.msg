# State of the regulator, published on every change and at a low fixed rate.
std_msgs/Header header
uint8 IDLE=0
uint8 ENGAGING=1
uint8 TRACKING=2
uint8 JOYSTICK=3
uint8 HAND_LOST=4
uint8 SINGULARITY=5              # slowing down near a singularity
uint8 JOINT_LIMIT=6              # motion stopped at a joint limit margin
uint8 ERROR=7
uint8 state
string state_name                # the state as text, e.g. "tracking"
string message                   # human-readable explanation
float32 manipulability           # condition-number based measure in [0..1], 1 = far from singularity
float32 input_age                # [s] since the last usable /hand arrived (NaN = none yet); slowing from 1.25 camera periods
float32 hand_latency             # [s] arrival of the latest /hand - its image stamp (includes a clock offset between hosts)
float32 loop_latency             # [s] this cycle's command published after its scheduled time (timer lag + step)
