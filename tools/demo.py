#!/usr/bin/env python3
"""`make demo`: run launch/demo.launch headless and report how the session went (exit 1 if it failed)."""
import json
import os
import socket
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REPORT = os.path.join(ROOT, "out", "demo_report.json")


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("localhost", 0))
        return sock.getsockname()[1]


def main() -> int:
    if os.path.exists(REPORT):
        os.remove(REPORT)
    launch = os.path.join(ROOT, "launch", "demo.launch")
    # a roscore of its own, so that no parameter left on another master can leak into the session
    env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{free_port()}")
    try:
        subprocess.run(["roslaunch", "--no-summary", launch, f"report:={REPORT}"] + sys.argv[1:], check=False,
                       timeout=600, env=env)
    except subprocess.TimeoutExpired:
        print("[demo] FAILED: the session did not end within 600 s")
        return 1
    if not os.path.exists(REPORT):
        print("[demo] FAILED: the session wrote no report (see the roslaunch output above)")
        return 1
    with open(REPORT, encoding="utf-8") as stream:
        ok = json.load(stream)["ok"]
    print(f"[demo] report: {REPORT}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
