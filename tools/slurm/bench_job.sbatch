#!/usr/bin/env bash
# One stage of a `jist bench` run on a Slurm cluster; tools/slurm/submit.sh submits all three
# with dependencies (prepare -> array of shards -> merge). Not meant to be submitted by hand,
# but it can be:
#
#   sbatch bench_job.sbatch prepare  [jist bench options]   # build the roadmaps into the cache
#   sbatch --array=0-7 bench_job.sbatch shard [options]     # shard $SLURM_ARRAY_TASK_ID of 8
#   sbatch bench_job.sbatch merge                           # merge the shards
#
# Environment (submit.sh exports it): JIST_BIN (the jist program), JIST_BENCH_OUT (a folder on
# a file system every node sees), JIST_BENCH_SHARDS (the array's size), JIST_CACHE_DIR (the
# shared roadmap cache, default $JIST_BENCH_OUT/cache), JIST_BENCH_PLOTS_OFF=1 (no plots).
#SBATCH --job-name=jist-bench
#SBATCH --nodes=1
#SBATCH --ntasks=1
set -euo pipefail

stage="${1:?usage: bench_job.sbatch prepare|shard|merge [jist bench options]}"
shift
: "${JIST_BIN:?set JIST_BIN to the jist program}"
: "${JIST_BENCH_OUT:?set JIST_BENCH_OUT to the output folder of the run}"
export JIST_CACHE_DIR="${JIST_CACHE_DIR:-$JIST_BENCH_OUT/cache}"
threads="${SLURM_CPUS_PER_TASK:-1}"

case "$stage" in
  prepare)
    # The roadmaps once, before the shards start, so no two shards build the same one.
    exec "$JIST_BIN" bench "$@" --prepare --threads "$threads"
    ;;
  shard)
    index="${SLURM_ARRAY_TASK_ID:?the shard stage runs as an array job}"
    count="${JIST_BENCH_SHARDS:-${SLURM_ARRAY_TASK_COUNT:?set JIST_BENCH_SHARDS}}"
    echo "jist bench shard $index/$count on $(hostname) with $threads threads"
    exec "$JIST_BIN" bench "$@" --shard "$index/$count" --threads "$threads" \
      --out "$JIST_BENCH_OUT/shards/$index"
    ;;
  merge)
    plots=()
    if [ "${JIST_BENCH_PLOTS_OFF:-0}" = 1 ]; then plots=(--no-plots); fi
    count="${JIST_BENCH_SHARDS:?set JIST_BENCH_SHARDS}"
    dirs=()
    for ((i = 0; i < count; ++i)); do dirs+=("$JIST_BENCH_OUT/shards/$i"); done
    exec "$JIST_BIN" bench-merge "${dirs[@]}" --out "$JIST_BENCH_OUT/merged" "${plots[@]}"
    ;;
  *)
    echo "bench_job.sbatch: unknown stage '$stage' (prepare, shard or merge)" >&2
    exit 2
    ;;
esac
