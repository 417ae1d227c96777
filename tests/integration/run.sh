#!/usr/bin/env bash
# Runs every rostest launch file under tests/integration/ (each starts its own roscore) and fails if any fails.
# Usage: tests/integration/run.sh [NAME_FILTER]
set -u
here="$(cd "$(dirname "$0")" && pwd)"
filter="${1:-}"
passed=0; failed=0; failed_names=()
export ROS_LOG_DIR="${ROS_LOG_DIR:-$(mktemp -d /tmp/jht_rostest_logs.XXXX)}"
for launch in "$here"/*.test; do
  [ -e "$launch" ] || continue
  name="$(basename "$launch" .test)"
  [[ -n "$filter" && "$name" != *"$filter"* ]] && continue
  echo "[rostest] $name"
  start=$(date +%s)
  # every <test> of the file prints its own RESULT line: all must be SUCCESS (rostest --text's exit status is not)
  if timeout 600 rostest --text jaco_teleop_tests "$(basename "$launch")" >"$ROS_LOG_DIR/$name.out" 2>&1 \
      && grep -q "RESULT: SUCCESS" "$ROS_LOG_DIR/$name.out" && ! grep -q "RESULT: FAIL" "$ROS_LOG_DIR/$name.out"; then
    passed=$((passed + 1)); echo "[rostest] $name: passed ($(( $(date +%s) - start )) s)"
  else
    failed=$((failed + 1)); failed_names+=("$name")
    echo "[rostest] $name: FAILED ($(( $(date +%s) - start )) s); last lines of its output:"
    tail -40 "$ROS_LOG_DIR/$name.out"
  fi
done
echo "integration: $passed passed, $failed failed"
[ "$failed" -eq 0 ] || { echo "failed: ${failed_names[*]} (logs in $ROS_LOG_DIR)"; exit 1; }
