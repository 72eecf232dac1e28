#!/usr/bin/env bash
# The sanitizer stage of tools/test.sh (docs/testing.md), with clang 14, each build in its own
# folder and only the targets its runs need:
#  1. build-asan: AddressSanitizer + UndefinedBehaviorSanitizer (float-cast overflow included,
#     every report fatal), with libFuzzer's coverage so the same build holds the fuzz targets.
#     Runs the Python-free unit-test programs below, the bad-input corpus against its `jist`
#     (tests/bad_input), every fuzz target over its seed corpus, and a short fuzz run of each
#     target (tools/fuzz.sh, FUZZ_SECONDS each).
#  2. build-tsan: ThreadSanitizer. Runs what has threads of its own: the parallel roadmap build
#     (the Roadmaps tests), `jist bench --threads 2`, and two `jist plan` processes building one
#     roadmap cache at once, then both reading it.
# Within CI's limit on 2 cores: about 25 minutes on top of the rest (docs/testing.md).
#
#   tools/sanitize.sh [asan|tsan|all]     (default all; tools/install-deps.sh --tests first)
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-all}
jobs=$(nproc)
fuzz_seconds=${FUZZ_SECONDS:-20}

# -O1 keeps the instrumented tests fast enough and the reports' stacks true; line tables only,
# because full debug information doubles the link time and the reports need only lines.
clang=(-G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14
       "-DCMAKE_C_FLAGS_RELEASE=-O1 -gline-tables-only" "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -gline-tables-only"
       -DJIST_BUILD_TESTS=ON -DJIST_BUILD_BENCHMARKS=OFF)
export ASAN_SYMBOLIZER_PATH=/usr/bin/llvm-symbolizer-14
export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:check_initialization_order=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tools/tsan.supp"
# Each build keeps its roadmaps to itself, away from the user's cache.
export JIST_CACHE_DIR

# The unit-test programs run under ASan + UBSan: the readers' bad-input tests (scene, plan and
# record files, robot, gripper and URDF import, the roadmap cache) and the fast unit tests of
# the geometry, kinematics, collision, grasp, planning and trajectory code. Left out: the e2e
# programs (test_e2e_*: whole plan-execute-render runs, minutes each uninstrumented), the
# renderer's (OSMesa is not instrumented, and its software rasteriser dominates their time),
# the baselines' (OMPL's planners, not instrumented, spend the time), and the ones that start
# Python, Node.js, Chromium or Slurm.
asan_tests=(
  test_pose test_planning_structures test_scene test_scene_families test_mesh_objects
  test_compose test_model_import test_urdf_import test_grippers test_robot_model
  test_kinematics_iiwa14 test_steering test_collision test_follow_up test_grasps test_jist
  test_benchmark test_sim_trajectory test_trajectory_export test_suction_seal
)
# Test cases of those programs left out under ASan, each minutes long when instrumented and
# running code that the cases kept run too: JIST's planning runs on every robot (the roadmap,
# heuristic, bad-problem, settings and plan-file cases stay), the thread and shard invariance of
# the benchmark (TSan runs the parallel benchmark), the FCL-MuJoCo agreement on 10,000 random
# configurations of every robot and scene but one, the plots (Python and matplotlib), and the
# UR5e's placement in a low cubby (the rule's whole search, twice; the other placement tests
# run its code).
asan_skip='^(Robots/JistSolves\..*|Jist\.(TheGoalForest|Shortcuts|ReTargeting|TheDirectSweep|TheSweep|ASweep|Regression|TheSameSeed|PlansAPlace).*'
asan_skip+='|BenchRun\.OutcomesDoNotDependOnThreadsOrShards|BenchPlots\..*|MenagerieTest\.TheUr5eReachesIntoALowCubby'
asan_skip+='|Scenes/FclAgreesWithMujoco\..*/(baxter_.*|sda10f_.*|iiwa14_shelf))( |$)'
fuzz_targets=(fuzz_scene fuzz_plan fuzz_records fuzz_roadmap fuzz_model_mjcf fuzz_urdf)

labels() { local IFS='|'; echo "^($*)\$"; }
stamp() { echo "sanitize: $* ($(date -u +%H:%M:%S))" >&2; }

if [ "$what" = asan ] || [ "$what" = all ]; then
  stamp "ASan + UBSan build"
  cmake -S . -B build-asan "${clang[@]}" -DJIST_SANITIZE=address -DJIST_BUILD_FUZZERS=ON >/dev/null
  ninja -C build-asan -j"$jobs" jist "${asan_tests[@]}" "${fuzz_targets[@]}"
  JIST_CACHE_DIR=$PWD/build-asan/test_cache/roadmaps
  stamp "ASan + UBSan: unit tests, and the fuzz targets over their seed corpora"
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -L "$(labels "${asan_tests[@]}" fuzz_corpus)" \
    -E "$asan_skip"
  stamp "ASan + UBSan: the bad-input corpus"
  python3 tests/bad_input/run_corpus.py build-asan/jist --jobs "$jobs" --timeout 600
  stamp "ASan + UBSan: fuzzing each target for ${fuzz_seconds}s"
  BUILD=build-asan ./tools/fuzz.sh "$fuzz_seconds" "${fuzz_targets[@]}"
fi

if [ "$what" = tsan ] || [ "$what" = all ]; then
  stamp "TSan build"
  cmake -S . -B build-tsan "${clang[@]}" -DJIST_SANITIZE=thread >/dev/null
  ninja -C build-tsan -j"$jobs" jist test_jist
  JIST_CACHE_DIR=$PWD/build-tsan/test_cache/roadmaps
  rm -rf "$JIST_CACHE_DIR" build-tsan/tsan-runs
  mkdir -p build-tsan/tsan-runs
  stamp "TSan: the parallel roadmap build"
  ctest --test-dir build-tsan --output-on-failure -L '^test_jist$' -R '^Roadmaps\.'
  stamp "TSan: jist bench on 2 threads"
  # Small: 2 setups x 2 planners x 2 trials under the suite's iteration cap, roadmaps of 300
  # vertices.
  build-tsan/jist bench --suite tiny --trials 2 --planners jist,rrtstar --roadmap-vertices 300 \
    --threads 2 --no-plots --quiet --out build-tsan/tsan-runs/bench >/dev/null
  stamp "TSan: two processes building one roadmap cache, then reading it"
  plan=(build-tsan/jist plan --robot iiwa14 --gripper vacuum --scene table --seed 1
        --iterations 300 --roadmap-vertices 300)
  # Status 1 (not solved within the cap) is an answer; TSan's reports exit 66.
  plan_ok() { "${plan[@]}" --out "build-tsan/tsan-runs/$1.json" >/dev/null || [ $? -eq 1 ]; }
  plan_ok a &
  first=$!
  plan_ok b
  wait "$first"
  plan_ok c
fi
stamp "done"
