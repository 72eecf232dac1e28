#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs and the pinned Python packages of
# requirements.txt (MuJoCo among them) into .venv.
#
#   tools/install-deps.sh              build jist, plan, execute, render, video, plots (the demo)
#   tools/install-deps.sh --tests      also GoogleTest, Google Benchmark and a one-node Slurm
#                                      cluster for the test suite (tools/test.sh)
#   tools/install-deps.sh --cluster    also Slurm and munge, for `jist bench` on a cluster
#
# Idempotent: what is already present is skipped, so it is cheap to run before every build.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev            # linear algebra
  libfcl-dev libccd-dev    # collision checking
  liburdfdom-dev liburdfdom-headers-dev  # URDF import
  libtinyxml2-dev          # MJCF composition
  libosmesa6-dev           # off-screen OpenGL rendering without display or GPU
  libpng-dev zlib1g-dev    # PNG output
  ffmpeg                   # MP4 encoding (H.264)
  nlohmann-json3-dev       # plan and result files
  libcli11-dev             # command-line parsing
  libompl-dev              # baseline planners (RRTConnect, RRT*)
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libode-dev  # named by OMPL's CMake package
  python3 python3-venv     # .venv for MuJoCo from PyPI and the Python package
  python3-matplotlib       # benchmark plots
)
cluster=(slurm-wlm munge)  # jist bench on a cluster (tools/slurm)
tests=(
  googletest libgtest-dev libgmock-dev  # the C++ tests
  libbenchmark-dev         # micro-benchmarks
  "${cluster[@]}"          # tests/slurm_bench_test.sh runs a one-node cluster
)

for arg in "$@"; do
  case "$arg" in
    --tests) packages+=("${tests[@]}") ;;
    --cluster) packages+=("${cluster[@]}") ;;
    -h|--help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "install-deps: unknown option '$arg' (allowed: --tests, --cluster)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}" >&2
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# MuJoCo (libmujoco, its headers and the `mujoco` module) and the Python tools, from PyPI.
cd "$(dirname "$0")/.."
stamp=.venv/.requirements.txt
if [ ! -x .venv/bin/python ]; then
  echo "install-deps: making .venv with $(command -v "${PYTHON:-python3}")" >&2
  "${PYTHON:-python3}" -m venv .venv
fi
if ! cmp -s requirements.txt "$stamp"; then
  echo "install-deps: installing requirements.txt into .venv" >&2
  .venv/bin/python -m pip install -q --disable-pip-version-check -r requirements.txt
  cp requirements.txt "$stamp"
fi
