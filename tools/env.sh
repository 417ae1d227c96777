# Environment for running the workspace: the venv first on PATH (it wraps Debian's python3), then the
# catkin devel space. Source it from the repository root or any directory: `source tools/env.sh`.
_jht_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="$_jht_root/.venv/bin:/usr/bin:$PATH"
# shellcheck disable=SC1091
source "$_jht_root/devel/setup.bash"
# the packages' command-line tools (check_arm, detect_hand, reproduce_thesis, generate_urdf, ...) by name
for _jht_scripts in "$_jht_root"/src/*/scripts; do export PATH="$PATH:$_jht_scripts"; done
unset _jht_scripts
# the rostest files and their test nodes form the (unbuilt) package jaco_teleop_tests
export ROS_PACKAGE_PATH="$_jht_root/tests/integration:$ROS_PACKAGE_PATH"
export ROS_HOME="${ROS_HOME:-$_jht_root/.make/ros_home}"
export PYTHONDONTWRITEBYTECODE=1
# Debian's numpy runs on the pthread OpenBLAS: with more than one BLAS thread, a 6x6 solve on a busy two-core
# machine stalls now and then (p99 7-15 ms against 0.04-0.06 ms on one thread, measured); our matrices are tiny
export OPENBLAS_NUM_THREADS="${OPENBLAS_NUM_THREADS:-1}"
unset _jht_root
