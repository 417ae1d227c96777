#!/usr/bin/env python3
"""launch-prefix for the hw_interface node under rostest: compiles the fake Kinova SDK (tests/unit/fake_kinova_sdk,
the real C ABI) into a temporary directory and runs the node it is given with ~kinova/sdk_path pointing at it.
With FAKE_KINOVA_LOG=PATH in the environment (the fake appends its calls and points there), it also starts PATH
afresh, keeps the node's stderr in PATH.stderr (echoed when the node ends) and writes its exit status to
PATH.exit, for a check node to read."""
import os
import shutil
import subprocess
import sys
import tempfile

from child_process import run_forwarding_signals

SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "unit", "fake_kinova_sdk", "fake_kinova_sdk.c")


def run_node(command, log_path: str) -> int:
    """Run ``command`` with its stderr in ``log_path``.stderr; its exit status, also written to ``log_path``.exit."""
    for suffix in ("", ".stderr", ".exit"):
        if os.path.exists(log_path + suffix):
            os.remove(log_path + suffix)
    own_stderr = os.dup(2)
    with open(log_path + ".stderr", "wb") as stderr:
        os.dup2(stderr.fileno(), 2)  # the child inherits it
        try:
            status = run_forwarding_signals(command)
        finally:
            os.dup2(own_stderr, 2)
    with open(log_path + ".stderr", "rb") as stderr:
        sys.stderr.buffer.write(stderr.read())
    with open(log_path + ".exit.tmp", "w", encoding="utf-8") as out:
        out.write(f"{status}\n")
    os.replace(log_path + ".exit.tmp", log_path + ".exit")
    return status


def main() -> int:
    directory = tempfile.mkdtemp(prefix="fake_kinova_sdk_")
    try:
        library = os.path.join(directory, "fake.so")
        subprocess.run(["gcc", "-Wall", "-Werror", "-shared", "-fPIC", "-o", library, SOURCE, "-lm"], check=True)
        command = sys.argv[1:] + [f"_kinova/sdk_path:={library}"]
        log_path = os.environ.get("FAKE_KINOVA_LOG", "")
        return run_node(command, log_path) if log_path else run_forwarding_signals(command)
    finally:
        shutil.rmtree(directory, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
