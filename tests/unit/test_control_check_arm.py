"""The iterative solver behind check_arm, and check_arm's contract (last line, exit code 2 on bad input)."""
import os
import re
import subprocess
import sys

import numpy as np

from control_arms import ARM_3DOF_URDF, IK_SETTINGS, JACO_HOME, arm_3dof_chain, jaco_chain
from jaco_hand_teleop.control.iterative_ik import solve_pose_iteratively

CHECK_ARM = os.path.join(os.path.dirname(__file__), "..", "..", "src", "jaco_hand_teleop", "scripts", "check_arm")


def test_reaches_a_nearby_pose_within_tolerance():
    jaco = jaco_chain()
    goal_q = JACO_HOME + np.array([0.2, -0.15, 0.1, 0.3, -0.2, 0.25])
    r = solve_pose_iteratively(jaco, jaco.fk(goal_q), JACO_HOME, IK_SETTINGS)
    assert r.converged and r.position_error <= 1e-3 and r.orientation_error <= 0.01
    fk = jaco.fk(r.q)
    assert np.linalg.norm(fk[:3, 3] - jaco.fk(goal_q)[:3, 3]) <= 1e-3


def test_three_dof_solves_position_only():
    arm = arm_3dof_chain()
    target = arm.fk(np.array([0.5, 0.4, 1.0]))
    target[:3, :3] = np.eye(3)                      # an orientation it cannot reach: ignored for 3 DOF
    r = solve_pose_iteratively(arm, target, np.array([0.0, 0.2, 0.6]), IK_SETTINGS)
    assert r.converged and np.linalg.norm(arm.fk(r.q)[:3, 3] - target[:3, 3]) <= 1e-3


def run_check_arm(*args):
    return subprocess.run([sys.executable, CHECK_ARM, *args], capture_output=True, text=True, timeout=60)


def test_last_line_format_and_verdict():
    out = run_check_arm(ARM_3DOF_URDF, "--base", "base", "--tip", "tool", "--paths", "2", "--targets", "3",
                        "--seed", "1")
    lines = out.stdout.strip().splitlines()
    last = lines[-1]
    assert re.fullmatch(r"check_arm: paths (\d+)/2 followed \(\d+\.\d%\), tracking p95 \d+\.\d mm, "
                        r"go-to-pose (\d+)/3 \(\d+\.\d%\), step \d+ us", last), last
    verdict = next(line for line in lines if line.startswith("verdict:"))
    followed, reached = (int(v) for v in re.findall(r"(\d+)/[23]", last))
    passed = followed == 2 and reached == 3 and "past a joint-limit margin: 0" in out.stdout
    assert verdict.startswith("verdict: PASS" if passed else "verdict: FAIL")
    assert out.returncode == (0 if passed else 1)


def test_bad_input_is_one_line_and_exit_2():
    for args in (["missing.urdf", "--base", "a", "--tip", "b"], [ARM_3DOF_URDF, "--base", "base", "--tip", "nope"],
                 [ARM_3DOF_URDF, "--base", "base", "--tip", "tool", "--paths", "0"],
                 [ARM_3DOF_URDF, "--base", "base"]):
        out = run_check_arm(*args)
        assert out.returncode == 2 and len(out.stderr.strip().splitlines()) == 1 and "Traceback" not in out.stderr
