#!/usr/bin/env python3
"""A stand-in for kinova-ros's driver node (run it as ``<prefix>_driver``) for the rostests: each
kinova_msgs/JointVelocity on ``in/joint_velocity`` [deg/s] is one 10 ms point queued in the arm's trajectory FIFO
(it runs after the points before it, so a late point after an early one costs no motion, and the arm stops when
the stream stops); ``out/joint_state`` every ``~status_interval``
(0.1 s, kinova-ros's default) with kinova-ros's names (``<prefix>_joint_<i>``, ``_joint_finger_<i>``,
``_joint_finger_tip_<i>``), raw angles in [0, 2 pi) [rad] and fingers at ticks * 80/6800 deg; ``in/home_arm``
(kinova_msgs/HomeArm) puts the arm at ``~home`` after ``~home_duration``; finger goals on
``fingers_action/finger_positions/goal`` set the fingers [ticks] at once."""
import collections
import threading
import time

import numpy as np
import rospy
from sensor_msgs.msg import JointState

from jaco_hw_interface.kinova_ros_msgs import HomeArm, HomeArmResponse, JointVelocity, SetFingersPositionActionGoal

POINT = 0.01  # [s] how long one velocity message drives the arm
FINGER_DEG_PER_TICK = 80.0 / 6800.0


class FakeKinovaRosDriver:
    def __init__(self):
        self.prefix = rospy.get_name().lstrip("/").rsplit("_driver", 1)[0]
        self.q = np.array(rospy.get_param("~initial"), float)  # [rad]
        self.home_position = np.array(rospy.get_param("~home"), float)
        self.home_duration = rospy.get_param("~home_duration", 0.3)
        self.fingers = np.zeros(3)  # [ticks]
        self.lock = threading.Lock()
        self.fifo = collections.deque()  # (start [s] monotonic, velocity [rad/s]) of the queued points, POINT each
        self.fifo_end = -np.inf  # [s] when the last queued point ends
        self.until = -np.inf  # [s] integrated up to here
        n = self.q.size
        self.names = [f"{self.prefix}_joint_{i + 1}" for i in range(n)] + \
            [f"{self.prefix}_joint_finger_{i + 1}" for i in range(3)] + \
            [f"{self.prefix}_joint_finger_tip_{i + 1}" for i in range(3)]
        self.state_pub = rospy.Publisher("~out/joint_state", JointState, queue_size=2)
        rospy.Subscriber("~in/joint_velocity", JointVelocity, self.on_velocity, queue_size=10, tcp_nodelay=True)
        rospy.Subscriber("~fingers_action/finger_positions/goal", SetFingersPositionActionGoal, self.on_fingers,
                         queue_size=1)
        rospy.Service("~in/home_arm", HomeArm, self.on_home)
        rospy.Timer(rospy.Duration(rospy.get_param("~status_interval", 0.1)), self.publish)

    def _advance(self, now: float) -> None:
        """Integrate the queued points up to ``now`` [s]; drop the finished ones."""
        while self.fifo:
            start, v = self.fifo[0]
            begin, end = max(start, self.until), min(start + POINT, now)
            if end > begin:
                self.q += v * (end - begin)
            if start + POINT > now:
                break
            self.fifo.popleft()
        self.until = max(self.until, now)

    def velocity(self, now: float) -> np.ndarray:
        """[rad/s] of the point running at ``now``."""
        return next((v for start, v in self.fifo if start <= now < start + POINT), np.zeros(self.q.size))

    def on_velocity(self, msg):
        now = time.monotonic()
        with self.lock:
            self._advance(now)
            start = max(now, self.fifo_end)
            self.fifo.append((start, np.radians([getattr(msg, f"joint{i + 1}") for i in range(self.q.size)])))
            self.fifo_end = start + POINT

    def on_fingers(self, msg):
        with self.lock:
            f = msg.goal.fingers
            self.fingers = np.array([f.finger1, f.finger2, f.finger3], float)

    def on_home(self, _req):
        time.sleep(self.home_duration)
        with self.lock:
            self.q = self.home_position.copy()
            self.fifo.clear()
            self.fifo_end = -np.inf
        return HomeArmResponse(homearm_result="KINOVA ARM HAS BEEN RETURNED HOME")

    def publish(self, _event):
        with self.lock:
            now = time.monotonic()
            self._advance(now)
            q = np.mod(self.q, 2 * np.pi)
            fingers = np.radians(self.fingers * FINGER_DEG_PER_TICK)
            v = self.velocity(now)
        msg = JointState(name=self.names)
        msg.header.stamp = rospy.Time.now()
        msg.position = list(q) + list(fingers) + [0.0] * 3
        msg.velocity = list(v) + [0.0] * 6
        msg.effort = [0.0] * len(self.names)
        self.state_pub.publish(msg)


if __name__ == "__main__":
    rospy.init_node("j2n6s300_driver")
    FakeKinovaRosDriver()
    rospy.spin()
