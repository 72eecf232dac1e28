#!/usr/bin/env bash
# Installs every Debian 12 package the project needs to build, test, render and benchmark.
# Idempotent: packages already present are skipped, so it is cheap to run before every build.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libmujoco-dev            # MuJoCo 2.2.2: models, kinematics, Jacobians, physics
  libqhull-dev             # named by the MuJoCo CMake package (its include path must exist)
  libeigen3-dev            # linear algebra
  libfcl-dev libccd-dev    # collision checking
  liburdfdom-dev liburdfdom-headers-dev  # URDF import
  libtinyxml2-dev          # MJCF composition
  libosmesa6-dev           # off-screen OpenGL rendering without display or GPU
  libpng-dev zlib1g-dev    # PNG output
  ffmpeg                   # MP4 encoding (H.264) and ffprobe in tests
  nlohmann-json3-dev       # plan and result files
  libcli11-dev             # command-line parsing
  libompl-dev              # baseline planners (RRTConnect, RRT*)
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libode-dev  # named by OMPL's CMake package
  googletest libgtest-dev libgmock-dev  # tests
  libbenchmark-dev         # micro-benchmarks
  python3 python3-matplotlib  # benchmark plots
  slurm-wlm munge          # jist bench on a cluster; tests/slurm_bench_test.sh runs a one-node cluster
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
