#!/usr/bin/env bash
# `jist run --replay`: the page a pick writes is the same from the command line and from the
# library (one run, deterministic), bad output paths are refused before planning, and the page
# works in headless Chromium (tests/replay_test.mjs: loads offline with no error and no
# request, the slider moves the robot, the grasp matches MuJoCo's own render of it).
#
#   tests/replay_test.sh path/to/jist path/to/replay_robot_mask SOURCE_DIR WORK_DIR CACHE_DIR
set -euo pipefail

usage="usage: replay_test.sh path/to/jist path/to/replay_robot_mask SOURCE_DIR WORK_DIR CACHE_DIR"
jist="$(realpath "${1:?$usage}")"
helper="$(realpath "${2:?$usage}")"
source_dir="$(realpath "${3:?$usage}")"
work="${4:?$usage}"
cache="${5:?$usage}"
fail() { echo "replay_test: FAIL: $*" >&2; exit 1; }

node_modules="$source_dir/replay/node_modules"
[ -x /usr/bin/chromium ] || fail "the test needs Debian's chromium: run tools/install-deps.sh --tests"
[ -f "$node_modules/playwright-core/package.json" ] ||
  fail "the test needs playwright-core in replay/node_modules: run tools/install-deps.sh --tests"
command -v node > /dev/null || fail "the test needs node: run tools/install-deps.sh"

rm -rf "$work"
mkdir -p "$work/cli"
run=(run --robot iiwa14 --gripper reflex --scene shelf --seed 3 --iterations 3000 --time 0
     --roadmap-vertices 4000 --cache-dir "$cache")

# Bad output paths: exit 2 at once, naming the option.
for bad in "$work/missing/run.html" "$work"; do
  status=0
  "$jist" "${run[@]}" --replay "$bad" > "$work/bad.out" 2> "$work/bad.err" || status=$?
  [ "$status" = 2 ] || fail "--replay $bad: exit status $status, expected 2"
  grep -q -- "--replay" "$work/bad.err" || fail "--replay $bad: the message does not name --replay: $(cat "$work/bad.err")"
done
echo "ok: --replay to a missing folder or to a folder exits 2"

# The library's run (with MuJoCo's robot mask at the grasp) and the command's.
"$helper" "$work/lib" "$cache" > "$work/lib.out"
echo "library: $(tail -1 "$work/lib.out")"
status=0
"$jist" "${run[@]}" --replay "$work/cli/run.html" --json "$work/cli/run.json" > "$work/cli.out" || status=$?
[ "$status" -le 1 ] || fail "jist run --replay: exit status $status: $(cat "$work/cli.out")"
grep -q "wrote $work/cli/run.html" "$work/cli.out" || fail "jist run does not report the replay: $(cat "$work/cli.out")"
cmp -s "$work/lib/run.html" "$work/cli/run.html" ||
  fail "the command's replay differs from the library's run of the same request"
size=$(stat -c %s "$work/cli/run.html")
echo "ok: the command writes the same page as the library ($size bytes)"
if grep -qiE '(src|href)=["'"'"']?(https?:)?//' "$work/cli/run.html"; then
  fail "the page refers to an external URL"
fi

node "$source_dir/tests/replay_test.mjs" "$node_modules" "$work/lib/run.html" \
  "$work/lib/grasp_robot_mask.png" "$work/shots"
