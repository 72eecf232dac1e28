#!/usr/bin/env bash
# The main job: builds jist (installing whatever is missing first) and runs `jist demo`.
set -euo pipefail
cd "$(dirname "$0")/.."
./tools/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target jist
./build/jist demo "$@"
