#!/usr/bin/env python3
"""`make demo`: run launch/demo.launch headless and report how the session went (exit 1 if it failed).

The terminal shows the session report, the routine's phases, warnings and errors; the whole roslaunch output goes
to out/demo.log. Arguments are passed to roslaunch (e.g. `mode:=joystick real_time_factor:=0.5 rviz:=true`);
`--verbose` shows everything; `--help` prints this text. Exit status: 0 the session passed, 1 it failed, 2 a
malformed argument.

Usage: python3 tools/demo.py [--verbose] [name:=value ...]"""
import json
import os
import socket
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "out")
REPORT = os.path.join(OUT, "demo_report.json")
LOG = os.path.join(OUT, "demo.log")
SHOWN = ("[demo]", "[WARN]", "[ERROR]", "[FATAL]", "synthetic camera:", "Traceback")
TIMEOUT = 600.0   # [s] wall clock


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("localhost", 0))
        return sock.getsockname()[1]


def run(args, verbose: bool) -> bool:
    """Run the launch, echoing the lines worth a person's attention; False when it had to be stopped."""
    # a roscore of its own, so that no parameter left on another master can leak into the session
    env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{free_port()}")
    command = ["roslaunch", "--no-summary", os.path.join(ROOT, "launch", "demo.launch"), f"report:={REPORT}"] + args
    deadline = time.monotonic() + TIMEOUT
    with open(LOG, "w", encoding="utf-8") as log, subprocess.Popen(
            command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, bufsize=1) as proc:
        for line in proc.stdout:
            log.write(line)
            if verbose or any(mark in line for mark in SHOWN):
                print(line.rstrip(), flush=True)
            if time.monotonic() > deadline:
                proc.terminate()
                return False
    return True


def main() -> int:
    if any(a in ("-h", "--help") for a in sys.argv[1:]):
        print(__doc__)
        return 0
    args = [a for a in sys.argv[1:] if a != "--verbose"]
    malformed = [a for a in args if ":=" not in a or a.startswith(":=")]
    if malformed:
        print(f"[demo] not a launch argument (want name:=value, or --verbose): {' '.join(malformed)}",
              file=sys.stderr)
        return 2
    os.makedirs(OUT, exist_ok=True)
    if os.path.exists(REPORT):
        os.remove(REPORT)
    print(f"[demo] starting the session (full log: {LOG})", flush=True)
    if not run(args, "--verbose" in sys.argv[1:]):
        print(f"[demo] FAILED: the session did not end within {TIMEOUT:.0f} s")
        return 1
    if not os.path.exists(REPORT):
        print(f"[demo] FAILED: the session wrote no report (see {LOG})")
        return 1
    with open(REPORT, encoding="utf-8") as stream:
        ok = json.load(stream)["ok"]
    print(f"[demo] report: {REPORT}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
