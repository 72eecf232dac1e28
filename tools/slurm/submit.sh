#!/usr/bin/env bash
# Runs `jist bench` across a Slurm cluster as three dependent jobs and merges the result:
#
#   1. prepare   one job builds (or loads) the roadmaps into the shared cache
#   2. shards    an array job of N tasks, task I runs `jist bench --shard I/N`
#   3. merge     `jist bench-merge` of the N slices into OUT/merged: the same records, CSV,
#                summary, OMPL logs and plots as one unsharded run
#
# Usage:
#   tools/slurm/submit.sh --out DIR --shards N [--cpus C] [--jist PATH] [--partition P]
#                         [--time-limit HH:MM:SS] [--no-plots] [--sbatch-arg ARG]...
#                         [-- JIST-BENCH-OPTIONS...]
# e.g. the paper's suite on 24 nodes' worth of 4-core tasks:
#   tools/slurm/submit.sh --out /shared/bench --shards 24 --cpus 4 -- --suite paper --trials 50
#
# DIR must be on a file system every node sees (it holds the roadmap cache, the shards and
# the merged outputs); so must the jist program and the project's models/ (JIST_DATA_DIR).
# The job ids are printed and written to DIR/jobs.txt (prepare=, array=, merge=); logs go to
# DIR/logs/. Wait for the merge job, e.g. `squeue -j $(grep merge= DIR/jobs.txt | cut -d= -f2)`.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
out="" shards="" cpus=2 jist="" partition="" time_limit="" no_plots=0
extra=()
bench_args=()
usage() { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "${BASH_SOURCE[0]}"; }
die() { echo "submit.sh: $*" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="${2:?--out needs a folder}"; shift 2 ;;
    --shards) shards="${2:?--shards needs a number}"; shift 2 ;;
    --cpus) cpus="${2:?--cpus needs a number}"; shift 2 ;;
    --jist) jist="${2:?--jist needs a path}"; shift 2 ;;
    --partition) partition="${2:?--partition needs a name}"; shift 2 ;;
    --time-limit) time_limit="${2:?--time-limit needs HH:MM:SS}"; shift 2 ;;
    --no-plots) no_plots=1; shift ;;
    --sbatch-arg) extra+=("${2:?--sbatch-arg needs a value}"); shift 2 ;;
    -h|--help) usage; exit 0 ;;
    --) shift; bench_args=("$@"); break ;;
    *) die "unknown option '$1' (see --help)" ;;
  esac
done
[ -n "$out" ] || die "--out: give the run's output folder (on a shared file system)"
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || die "--shards '$shards': expected a positive integer"
[[ "$cpus" =~ ^[1-9][0-9]*$ ]] || die "--cpus '$cpus': expected a positive integer"
if [ -z "$jist" ]; then jist="$(command -v jist || true)"; fi
[ -n "$jist" ] && [ -x "$jist" ] || die "--jist '$jist': not an executable jist program"
[ ${#bench_args[@]} -gt 0 ] || bench_args=(--suite paper)
for a in "${bench_args[@]}"; do
  case "$a" in
    --out|--out=*|--shard|--shard=*|--threads|--threads=*|--prepare|--list)
      die "jist bench option '$a': submit.sh sets it itself (--cpus sets the threads)" ;;
  esac
done
command -v sbatch > /dev/null || die "sbatch not found: is this a Slurm login node?"

mkdir -p "$out/logs" "$out/shards"
out="$(cd "$out" && pwd)"
jist="$(cd "$(dirname "$jist")" && pwd)/$(basename "$jist")"
# The suite must be valid before anything is queued (bad options fail here, not in a job).
"$jist" bench "${bench_args[@]}" --list > "$out/suite.txt"

common=(--parsable --export="ALL,JIST_BIN=$jist,JIST_BENCH_OUT=$out,JIST_BENCH_SHARDS=$shards,JIST_BENCH_PLOTS_OFF=$no_plots")
[ -n "$partition" ] && common+=(--partition="$partition")
[ -n "$time_limit" ] && common+=(--time="$time_limit")
common+=("${extra[@]}")
job="$here/bench_job.sbatch"

prepare=$(sbatch "${common[@]}" --job-name=jist-bench-prepare --cpus-per-task="$cpus" \
  --output="$out/logs/prepare_%j.out" "$job" prepare "${bench_args[@]}")
array=$(sbatch "${common[@]}" --job-name=jist-bench-shard --cpus-per-task="$cpus" \
  --dependency="afterok:$prepare" --array="0-$((shards - 1))" \
  --output="$out/logs/shard_%A_%a.out" "$job" shard "${bench_args[@]}")
merge=$(sbatch "${common[@]}" --job-name=jist-bench-merge --cpus-per-task=1 \
  --dependency="afterok:$array" --output="$out/logs/merge_%j.out" "$job" merge)
# --parsable prints "id" or "id;cluster".
prepare="${prepare%%;*}" array="${array%%;*}" merge="${merge%%;*}"
printf 'prepare=%s\narray=%s\nmerge=%s\n' "$prepare" "$array" "$merge" > "$out/jobs.txt"
echo "submitted: prepare job $prepare, array job $array ($shards shards x $cpus cpus), merge job $merge"
echo "merged outputs will be in $out/merged (logs in $out/logs)"
