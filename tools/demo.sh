#!/usr/bin/env bash
# The main job: builds jist (installing whatever is missing first) and runs `jist demo`.
set -euo pipefail
cd "$(dirname "$0")/.."
./tools/install-deps.sh
# The tests and micro-benchmarks need packages the demo does not (install-deps.sh --tests).
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DJIST_BUILD_TESTS=OFF -DJIST_BUILD_BENCHMARKS=OFF
cmake --build build -j"$(nproc)" --target jist
./build/jist demo "$@"
