#!/usr/bin/env bash
# Fuzzes each libFuzzer target of tests/fuzz from its seed corpus for SECONDS (default 20),
# one target at a time (docs/testing.md). New inputs go to a scratch folder, never into the
# committed corpus; a crash, leak, UB report, timeout or out-of-memory input is written to
# OUT/<target>/ and the script exits non-zero after the other targets have run.
#
#   tools/fuzz.sh [SECONDS] [TARGET...]     BUILD (default build-asan) holds the targets
#                                           (tools/sanitize.sh builds them); OUT default
#                                           BUILD/fuzz-out
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
shift || true
build=${BUILD:-build-asan}
out=${OUT:-$build/fuzz-out}
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(fuzz_scene fuzz_plan fuzz_records fuzz_roadmap fuzz_model_mjcf fuzz_urdf)
fi
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
if [ -z "${ASAN_SYMBOLIZER_PATH:-}" ] && [ -x /usr/bin/llvm-symbolizer-14 ]; then
  export ASAN_SYMBOLIZER_PATH=/usr/bin/llvm-symbolizer-14
fi

# The largest input worth mutating (the seeds' sizes, with room) and the slowest a single
# input may be before it counts as a hang: loading an MJCF model into MuJoCo takes up to a
# second under ASan, the JSON and binary readers milliseconds.
max_len() {
  case "$1" in
    fuzz_model_mjcf) echo 12000 ;;
    fuzz_roadmap) echo 65536 ;;
    fuzz_records|fuzz_plan) echo 32768 ;;
    *) echo 8192 ;;
  esac
}
# JSON tokens for the JSON readers; the others' inputs are XML or binary.
dict_of() {
  case "$1" in
    fuzz_scene|fuzz_plan|fuzz_records) echo "-dict=tests/fuzz/json.dict" ;;
  esac
}
timeout_of() {
  case "$1" in
    fuzz_model_mjcf|fuzz_urdf) echo 20 ;;
    *) echo 10 ;;
  esac
}

status=0
for t in "${targets[@]}"; do
  exe=$build/fuzz/$t
  if [ ! -x "$exe" ]; then
    echo "fuzz: $exe is missing; build it with tools/sanitize.sh or ninja -C $build $t" >&2
    exit 2
  fi
  mkdir -p "$out/$t/corpus"
  log=$out/$t/log.txt
  echo "fuzz: $t for ${seconds}s" >&2
  if ! "$exe" -max_total_time="$seconds" -max_len="$(max_len "$t")" -timeout="$(timeout_of "$t")" \
       -rss_limit_mb=2560 -print_final_stats=1 $(dict_of "$t") -artifact_prefix="$out/$t/" \
       "$out/$t/corpus" "tests/fuzz/corpus/$t" > "$log" 2>&1; then
    echo "fuzz: $t FOUND A FAILURE (artifact in $out/$t/):" >&2
    grep -E "ERROR|runtime error|Test unit written|SUMMARY" "$log" | head -20 >&2 || true
    status=1
  fi
  grep -E "^#[0-9]+ *DONE|stat::number_of_executed_units|^Done" "$log" | tail -2 >&2 || true
done
exit $status
