"""Shared by the rostest launch-prefix scripts: run the node they wrap and pass roslaunch's signals on to it."""
import signal
import subprocess
from typing import Dict, List, Optional


def run_forwarding_signals(command: List[str], env: Optional[Dict[str, str]] = None) -> int:
    """Run ``command`` (with ``env``), forwarding SIGINT and SIGTERM to it; its exit status."""
    child = subprocess.Popen(command, env=env)
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda signum, _frame: child.send_signal(signum))
    return child.wait()
