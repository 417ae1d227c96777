"""Command-line contracts of reproduce_thesis and tools/demo.py: --help prints usage and does nothing else, a bad
argument is one line on stderr with exit status 2."""
import os
import subprocess
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
REPRODUCE = os.path.join(ROOT, "src", "jaco_hand_teleop", "scripts", "reproduce_thesis")
DEMO = os.path.join(ROOT, "tools", "demo.py")


def run(*args):
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, timeout=60)


def test_reproduce_thesis_help_writes_nothing(tmp_path):
    out_dir = tmp_path / "never"
    result = run(REPRODUCE, "--help", "--out", str(out_dir))
    assert result.returncode == 0
    assert "--out" in result.stdout and "round-off" in result.stdout
    assert not out_dir.exists()


def test_reproduce_thesis_bad_argument_is_one_line():
    result = run(REPRODUCE, "--no-such-flag")
    assert result.returncode == 2
    assert len(result.stderr.strip().splitlines()) == 1 and "usage" in result.stderr


def test_demo_help_and_malformed_argument():
    assert run(DEMO, "--help").returncode == 0
    result = run(DEMO, "mode=joystick")   # ':=' forgotten: caught before any roslaunch starts
    assert result.returncode == 2
    assert len(result.stderr.strip().splitlines()) == 1 and "mode=joystick" in result.stderr
