"""The start-up check that tells a node on a multi-host graph when other hosts cannot reach it."""
import socket

from jaco_hand_teleop.network_reachability import reachability_warning

HOSTS = {"vm": ["127.0.0.1"], "arm-pc": ["10.0.0.2"], "cam-pc": ["10.0.0.1"], "localhost": ["127.0.0.1"]}


def resolve(name):
    if name in HOSTS:
        return HOSTS[name]
    try:
        socket.inet_aton(name)
        return [name]
    except OSError:
        raise OSError(f"unknown host {name}") from None


def test_single_host_never_warns():
    assert reachability_warning({"ROS_MASTER_URI": "http://localhost:11311"}, "vm", resolve) is None
    assert reachability_warning({}, "vm", resolve) is None
    assert reachability_warning({"ROS_MASTER_URI": "http://vm:11311"}, "vm", resolve) is None


def test_remote_master_with_a_loopback_host_name_warns():
    warning = reachability_warning({"ROS_MASTER_URI": "http://10.0.0.2:11311"}, "vm", resolve)
    assert "other hosts cannot reach" in warning and "127.0.0.1" in warning and "ROS_IP" in warning


def test_remote_master_with_an_unresolvable_host_name_warns():
    warning = reachability_warning({"ROS_MASTER_URI": "http://arm-pc:11311"}, "nowhere", resolve)
    assert "does not resolve" in warning


def test_ros_ip_set_is_enough_unless_it_is_loopback():
    env = {"ROS_MASTER_URI": "http://arm-pc:11311", "ROS_IP": "10.0.0.1"}
    assert reachability_warning(env, "vm", resolve) is None
    env["ROS_IP"] = "127.0.0.1"
    assert "ROS_IP=127.0.0.1 is a loopback" in reachability_warning(env, "vm", resolve)
    env = {"ROS_MASTER_URI": "http://arm-pc:11311", "ROS_HOSTNAME": "cam-pc"}
    assert reachability_warning(env, "vm", resolve) is None


def test_a_host_name_that_resolves_to_the_network_is_fine():
    assert reachability_warning({"ROS_MASTER_URI": "http://arm-pc:11311"}, "cam-pc", resolve) is None
