"""The ROS side of the kinova_ros backend: topics and services of a running kinova-ros driver ``/<prefix>_driver``
(publishers, subscriber and service proxy only; the backend decides what to send)."""
import threading
from typing import Dict, Optional, Sequence

import rospy
from sensor_msgs.msg import JointState

from jaco_hand_teleop.errors import HardwareError
from jaco_hw_interface.kinova_ros_msgs import HomeArm, JointVelocity, SetFingersPositionActionGoal
from jaco_hw_interface.kinova_ros_state import DriverSample, select_joints


class KinovaRosDriverLink:
    """Connection to ``/<prefix>_driver``: the latest ``out/joint_state`` (arrival stamped with ROS time),
    ``in/joint_velocity``, ``fingers_action/finger_positions/goal`` and the ``in/home_arm`` service."""

    def __init__(self, prefix: str, arm_names: Sequence[str], finger_names: Sequence[str]):
        self.namespace = f"/{prefix}_driver"
        self.state_topic = f"{self.namespace}/out/joint_state"
        self.home_service = f"{self.namespace}/in/home_arm"
        self.arm_names, self.finger_names = list(arm_names), list(finger_names)
        self._lock = threading.Lock()
        self._latest: Optional[DriverSample] = None
        self.bad_state = ""  # the last malformed joint state's problem, "" when none
        self.velocity_pub = rospy.Publisher(f"{self.namespace}/in/joint_velocity", JointVelocity, queue_size=10,
                                            tcp_nodelay=True)
        self.finger_pub = rospy.Publisher(f"{self.namespace}/fingers_action/finger_positions/goal",
                                          SetFingersPositionActionGoal, queue_size=1)
        self.state_sub = rospy.Subscriber(self.state_topic, JointState, self._on_state, queue_size=1,
                                          tcp_nodelay=True)

    def _on_state(self, msg: JointState) -> None:
        arrival = rospy.get_time()
        try:
            arm = select_joints(msg.name, msg.position, self.arm_names, self.state_topic)
            fingers = select_joints(msg.name, msg.position, self.finger_names, self.state_topic)
            effort = select_joints(msg.name, msg.effort, self.arm_names, self.state_topic) \
                if len(msg.effort) == len(msg.name) else arm * 0.0
        except ValueError as exc:
            self.bad_state = str(exc)
            return
        with self._lock:
            self._latest = DriverSample(msg.header.stamp.to_sec(), arrival, arm, fingers, effort)

    def latest(self) -> Optional[DriverSample]:
        """The newest well-formed joint state, None before the first."""
        with self._lock:
            return self._latest

    def send_velocity(self, fields: Dict[str, float]) -> None:
        """One kinova_msgs/JointVelocity [deg/s]."""
        self.velocity_pub.publish(JointVelocity(**fields))

    def send_fingers(self, ticks: Sequence[float], goal_id: str) -> None:
        """A SetFingersPosition goal [ticks] on the action's goal topic (what an action client sends)."""
        goal = SetFingersPositionActionGoal()
        goal.header.stamp = goal.goal_id.stamp = rospy.Time.now()
        goal.goal_id.id = goal_id
        padded = list(ticks) + [0.0] * (3 - len(ticks))
        goal.goal.fingers.finger1, goal.goal.fingers.finger2, goal.goal.fingers.finger3 = padded[:3]
        self.finger_pub.publish(goal)

    def home(self, timeout: float) -> str:
        """Call ``in/home_arm`` (the driver moves the arm to Kinova's home, then initialises the fingers) and wait
        for it to return; HardwareError when the service is missing or fails within ``timeout`` [s]."""
        try:
            rospy.wait_for_service(self.home_service, timeout=timeout)
            return rospy.ServiceProxy(self.home_service, HomeArm)().homearm_result
        except (rospy.ROSException, rospy.ServiceException) as exc:
            raise HardwareError(f"{self.home_service}: {exc}") from None

    def close(self) -> None:
        for handle in (self.state_sub, self.velocity_pub, self.finger_pub):
            handle.unregister()
