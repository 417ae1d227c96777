"""Can other hosts reach this ROS node? ROS 1 nodes advertise an address (ROS_IP, ROS_HOSTNAME or the machine's
host name) that every other host must be able to connect to; when it is a loopback address nothing flows between
hosts and nothing says why. Pure: the environment, the host name and the resolver are passed in."""
import ipaddress
from typing import Callable, List, Mapping, Optional
from urllib.parse import urlparse

LOCAL_NAMES = ("localhost", "localhost.localdomain", "ip6-localhost")


def _is_loopback(address: str) -> bool:
    try:
        return ipaddress.ip_address(address).is_loopback
    except ValueError:
        return address in LOCAL_NAMES


def _addresses(name: str, resolve: Callable[[str], List[str]]) -> List[str]:
    try:
        return list(resolve(name))
    except OSError:
        return []


def reachability_warning(env: Mapping[str, str], hostname: str,
                         resolve: Callable[[str], List[str]]) -> Optional[str]:
    """A one-line warning when this node's advertised address cannot be reached from the master's host, else None.
    ``env`` holds ROS_MASTER_URI / ROS_IP / ROS_HOSTNAME; ``resolve(name)`` gives the IP addresses a name resolves
    to here (raising OSError when it does not resolve)."""
    master_host = urlparse(env.get("ROS_MASTER_URI", "http://localhost:11311")).hostname or "localhost"
    master_addresses = _addresses(master_host, resolve) or [master_host]
    if master_host in LOCAL_NAMES or master_host == hostname or all(_is_loopback(a) for a in master_addresses):
        return None     # one host: loopback is fine
    override = env.get("ROS_IP") or env.get("ROS_HOSTNAME")
    if override:
        addresses = _addresses(override, resolve) or [override]
        if all(_is_loopback(a) for a in addresses):
            variable = "ROS_IP" if env.get("ROS_IP") else "ROS_HOSTNAME"
            return (f"{variable}={override} is a loopback address, but the master ({master_host}) is on another "
                    "host: other hosts cannot reach this node; set it to this machine's address on the network "
                    "they share")
        return None
    addresses = _addresses(hostname, resolve)
    if not addresses or all(_is_loopback(a) for a in addresses):
        resolved = f"resolves to {', '.join(addresses)}" if addresses else "does not resolve"
        return (f"ROS_IP and ROS_HOSTNAME are not set and this node advertises itself as '{hostname}', which "
                f"{resolved} here: other hosts cannot reach it (the master, {master_host}, is on another host); "
                "set ROS_IP to this machine's address on the network they share")
    return None
