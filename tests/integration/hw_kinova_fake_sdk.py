#!/usr/bin/env python3
"""launch-prefix for the hw_interface node under rostest: compiles the fake Kinova SDK (tests/unit/fake_kinova_sdk,
the real C ABI) into a temporary directory and runs the node it is given with ~kinova/sdk_path pointing at it."""
import os
import shutil
import subprocess
import sys
import tempfile

from child_process import run_forwarding_signals

SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "unit", "fake_kinova_sdk", "fake_kinova_sdk.c")


def main() -> int:
    directory = tempfile.mkdtemp(prefix="fake_kinova_sdk_")
    try:
        library = os.path.join(directory, "fake.so")
        subprocess.run(["gcc", "-Wall", "-Werror", "-shared", "-fPIC", "-o", library, SOURCE, "-lm"], check=True)
        return run_forwarding_signals(sys.argv[1:] + [f"_kinova/sdk_path:={library}"])
    finally:
        shutil.rmtree(directory, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
