#!/usr/bin/env python3
"""`make demo`: run launch/demo.launch headless and report how the session went (exit 1 if it failed)."""
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REPORT = os.path.join(ROOT, "out", "demo_report.json")


def main() -> int:
    if os.path.exists(REPORT):
        os.remove(REPORT)
    launch = os.path.join(ROOT, "launch", "demo.launch")
    try:
        subprocess.run(["roslaunch", "--no-summary", launch, f"report:={REPORT}"] + sys.argv[1:], check=False,
                       timeout=600)
    except subprocess.TimeoutExpired:
        print("[demo] FAILED: the session did not end within 600 s")
        return 1
    if not os.path.exists(REPORT):
        print("[demo] FAILED: the session wrote no report (see the roslaunch output above)")
        return 1
    with open(REPORT, encoding="utf-8") as stream:
        summary = json.load(stream)["summary"]
    print(f"[demo] report: {REPORT}")
    return 0 if summary.get("ok") else 1


if __name__ == "__main__":
    sys.exit(main())
