"""The kinova_msgs types the kinova_ros backend exchanges with Kinova's kinova-ros driver, generated at import from
their definition text (Debian packages no kinova_msgs). The field lists are kinova-ros's own (kinova_msgs/msg,
srv, action), so the md5sums, which ROS compares when a topic or service connects, are the real package's."""
import genmsg.gentools
import genmsg.msg_loader
import genpy.dynamic

SEPARATOR = "=" * 80 + "\n"

JOINT_VELOCITY = "float32 joint1\nfloat32 joint2\nfloat32 joint3\nfloat32 joint4\nfloat32 joint5\n" \
                 "float32 joint6\nfloat32 joint7\n"  # [deg/s] one per actuator
FINGER_POSITION = "float32 finger1\nfloat32 finger2\nfloat32 finger3\n"  # [ticks] 0 open .. ~6800 closed
HEADER = "uint32 seq\ntime stamp\nstring frame_id\n"
GOAL_ID = "time stamp\nstring id\n"
# SetFingersPosition.action's goal ("kinova_msgs/FingerPosition fingers") as genaction expands it into the goal
# topic's message, with the definitions it depends on appended the way ROS transmits a full definition
SET_FINGERS_POSITION_ACTION_GOAL = (
    "Header header\nactionlib_msgs/GoalID goal_id\nSetFingersPositionGoal goal\n"
    + SEPARATOR + "MSG: std_msgs/Header\n" + HEADER
    + SEPARATOR + "MSG: actionlib_msgs/GoalID\n" + GOAL_ID
    + SEPARATOR + "MSG: kinova_msgs/SetFingersPositionGoal\nFingerPosition fingers\n"
    + SEPARATOR + "MSG: kinova_msgs/FingerPosition\n" + FINGER_POSITION)
HOME_ARM = "---\nstring homearm_result\n"  # HomeArm.srv: empty request


def _messages():
    classes = {}
    for name, text in (("kinova_msgs/JointVelocity", JOINT_VELOCITY), ("kinova_msgs/FingerPosition", FINGER_POSITION),
                       ("kinova_msgs/SetFingersPositionActionGoal", SET_FINGERS_POSITION_ACTION_GOAL),
                       ("kinova_msgs/HomeArmRequest", ""), ("kinova_msgs/HomeArmResponse", "string homearm_result\n")):
        classes.update(genpy.dynamic.generate_dynamic(name, text))
    return classes


def _service_md5(name: str, text: str) -> str:
    context = genmsg.msg_loader.MsgContext.create_default()
    return genmsg.gentools.compute_md5(context, genmsg.msg_loader.load_srv_from_string(context, text, name))


_CLASSES = _messages()
JointVelocity = _CLASSES["kinova_msgs/JointVelocity"]
FingerPosition = _CLASSES["kinova_msgs/FingerPosition"]
SetFingersPositionActionGoal = _CLASSES["kinova_msgs/SetFingersPositionActionGoal"]
HomeArmRequest = _CLASSES["kinova_msgs/HomeArmRequest"]
HomeArmResponse = _CLASSES["kinova_msgs/HomeArmResponse"]


class HomeArm:
    """The kinova_msgs/HomeArm service type (in/home_arm: MoveHome, then InitFingers)."""

    _type = "kinova_msgs/HomeArm"
    _md5sum = _service_md5(_type, HOME_ARM)
    _request_class = HomeArmRequest
    _response_class = HomeArmResponse
