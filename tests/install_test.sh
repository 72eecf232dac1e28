#!/usr/bin/env bash
# `cmake --install` gives a usable package: a downstream project finds it with find_package(jist),
# links jist::jist, and plans and executes a pick on the installed data; jist.pc describes the
# same libraries; the installed `jist bench` finds its plot script.
#   tests/install_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
prefix=$work/prefix

cmake --install "$build" --prefix "$prefix" > "$work/install.log"
for f in include/jist/jist/jist.h include/jist/common/version.h lib/cmake/jist/jistConfig.cmake \
         lib/cmake/jist/jistTargets.cmake lib/pkgconfig/jist.pc share/jist/tools/bench_plots.py \
         share/jist/models share/jist/scenes/table.json bin/jist; do
  [ -e "$prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done

# The installed data, not the source tree's.
export JIST_DATA_DIR=$prefix/share/jist JIST_CACHE_DIR=$work/cache

cmake -S "$source/tests/downstream" -B "$work/app" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/app" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
"$work/app/app" | tee "$work/app.log"
grep -q "picked" "$work/app.log" || { echo "the downstream app did not pick"; exit 1; }

PKG_CONFIG_PATH=$prefix/lib/pkgconfig pkg-config --cflags --libs jist > "$work/pc.txt"
include=$(tr ' ' '\n' < "$work/pc.txt" | grep -m1 '^-I' | sed 's/^-I//')
[ "$(realpath "$include")" = "$(realpath "$prefix/include/jist")" ] ||
  { echo "jist.pc: include dir '$include' is not the installed one"; exit 1; }
grep -q -- "-ljist_testbed" "$work/pc.txt" || { echo "jist.pc: no libraries"; exit 1; }

"$prefix/bin/jist" --version | grep -q "^jist " || { echo "installed jist --version"; exit 1; }
"$prefix/bin/jist" bench --suite tiny --planners jist --trials 1 --setups pick_iiwa14_reflex_table \
  --out "$work/bench" > "$work/bench.log" 2>&1 || { cat "$work/bench.log"; exit 1; }
[ -s "$work/bench/plots/success_rate.png" ] || { echo "installed jist bench drew no plots"; cat "$work/bench.log"; exit 1; }
echo "install test passed"
