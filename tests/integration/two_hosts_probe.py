#!/usr/bin/env python3
"""Run on the arm's host of the two-host test: listens for ``duration`` seconds and prints one JSON line: how many
/hand messages arrived, the regulator states seen, how far the tool travelled, and the largest joint speed."""
import json
import sys

import numpy as np
import rospy
from sensor_msgs.msg import JointState

from jaco_description.model_paths import BASE_LINK, TIP_LINK, urdf_path
from jaco_hand_teleop.kinematic_chain import KinematicChain
from jaco_hand_teleop.msg import HandObservation, TeleopStatus


def main() -> int:
    duration = float(sys.argv[1])
    rospy.init_node("two_hosts_probe", disable_signals=True)
    chain = KinematicChain.from_urdf_file(urdf_path("j2n6s300"), BASE_LINK, TIP_LINK)
    log = dict(hands=0, states=[], tool=[], speed=0.0)

    def on_joints(msg):
        pos = dict(zip(msg.name, msg.position))
        if all(n in pos for n in chain.joint_names):
            log["tool"].append(chain.fk([pos[n] for n in chain.joint_names])[:3, 3])
            log["speed"] = max(log["speed"], max(abs(v) for v in msg.velocity[:chain.dof]))

    def on_status(msg):
        if not log["states"] or log["states"][-1] != msg.state_name:
            log["states"].append(msg.state_name)

    rospy.Subscriber("/joint_states", JointState, on_joints, queue_size=20)
    rospy.Subscriber("/hand", HandObservation, lambda _m: log.__setitem__("hands", log["hands"] + 1), queue_size=20)
    rospy.Subscriber("/regulator/status", TeleopStatus, on_status, queue_size=20)
    end = rospy.get_time() + duration
    while rospy.get_time() < end and not rospy.is_shutdown():
        rospy.sleep(0.1)
    tool = np.array(log["tool"]) if log["tool"] else np.zeros((1, 3))
    travel = float(np.sum(np.linalg.norm(np.diff(tool, axis=0), axis=1))) if len(tool) > 1 else 0.0
    print(json.dumps(dict(hands=log["hands"], states=log["states"], tool_travel=travel, joint_states=len(log["tool"]),
                          max_joint_speed=log["speed"])), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
