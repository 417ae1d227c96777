"""Start-up shared by the project's nodes: ``rospy.init_node`` plus a warning, at WARN, when other hosts could not
reach this node (see :mod:`jaco_hand_teleop.network_reachability`)."""
import os
import socket
from typing import List

import rospy

from jaco_hand_teleop.network_reachability import reachability_warning


def _resolve(name: str) -> List[str]:
    """The IP addresses ``name`` resolves to here (socket.gaierror, an OSError, when it does not)."""
    return sorted({info[4][0] for info in socket.getaddrinfo(name, None)})


def init_node(name: str, **kwargs) -> None:
    """``rospy.init_node(name, **kwargs)``, then say so when the advertised address is unreachable from the
    master's host."""
    rospy.init_node(name, **kwargs)
    warning = reachability_warning(os.environ, socket.gethostname(), _resolve)
    if warning:
        rospy.logwarn(f"{rospy.get_name()}: {warning}")
