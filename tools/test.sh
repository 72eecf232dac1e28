#!/usr/bin/env bash
# Builds the project and runs the whole test suite: the C++ tests with ctest, then the Python
# package (pip install . into .venv) with pytest, then the sanitizer stage (tools/sanitize.sh:
# ASan + UBSan, the fuzz targets, TSan; docs/testing.md). Installs whatever is missing first.
set -euo pipefail
cd "$(dirname "$0")/.."
./tools/install-deps.sh --tests
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DJIST_BUILD_TESTS=ON -DJIST_BUILD_BENCHMARKS=ON
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)"
# The package, built in build/python so a rebuild is incremental, then its tests.
.venv/bin/python -m pip install -q --disable-pip-version-check --no-build-isolation \
  --config-settings=build-dir=build/python .
.venv/bin/python -m pytest -q python/tests
# The sanitizer builds, in build-asan and build-tsan (about 25 minutes on 2 cores).
./tools/sanitize.sh
