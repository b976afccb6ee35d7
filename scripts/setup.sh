#!/usr/bin/env bash
# Installs what rigidcal needs from Debian 12's packages (idempotent; as root, or with sudo), then
# configures and builds into build/. Safe to run again: it installs only what is missing and
# rebuilds only what changed.
#
#   scripts/setup.sh            install + build
#   scripts/setup.sh --no-build install only
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev                              # calib, kinematics
  libopencv-dev libopencv-contrib-dev        # ArUco, OpenCV's hand-eye solvers
  libpcl-dev                                 # point clouds
  libmujoco-dev                              # the simulator (MuJoCo 2.2.2)
  libegl-dev libgl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri   # headless OpenGL through EGL
  liburdfdom-dev                             # the arm models
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libzstd-dev liblz4-dev                     # bag/: MCAP's chunk compressions (rigidcal import)
  # CI's sanitizer and fuzzing steps (.ci/sanitize.sh, .ci/fuzz.sh): clang with libFuzzer and its
  # sanitizer runtimes; ccache spares a rerun of the second tree (build-asan) a full compile
  clang libclang-rt-14-dev ccache
  clang-format-14 clang-tidy-14              # CI's format check (scripts/check-format.sh), .clang-tidy
  # The ROS 1 backend (rig/ros/: rigidcal record --backend ros, rigidcal sim-node) and its test's
  # roscore (python3-roslaunch has roscore, rosout its logging node; rostopic and the Python
  # messages it decodes, for debugging against rigidcal sim-node)
  libroscpp-dev libstd-msgs-dev libsensor-msgs-dev libgeometry-msgs-dev
  python3-roslaunch rosout python3-rostopic python3-sensor-msgs python3-geometry-msgs
  # `rigidcal import` of ROS 1 bags (bag/ros1_bag.h: librosbag-storage; its header includes ROS 2's
  # pluginlib, which needs rcpputils' and ament_index_cpp's headers) and the test's recorder
  # (librosbag-dev: rosbag::Recorder, the library `rosbag record` runs)
  librosbag-storage-dev librcpputils-dev libament-index-cpp-dev librosbag-dev
  # The Slurm test (tests/slurm_sweep.sh): a single-node Slurm of its own runs the example sweep
  # scripts (slurmctld, slurmd, sbatch; munged authenticates them)
  slurm-wlm munge
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# node and npm for the MCAP reference writer's scripts (scripts/mcap/: the fixtures and the MCAP
# end-to-end test, ros_mcap_import_calibrates): Debian's, unless a node with npm is already there
# (another vendor's nodejs package bundles npm, and Debian's npm would conflict with it).
command -v npm > /dev/null || missing+=(nodejs npm)
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# scripts/mcap's npm packages, at the versions its package-lock.json pins (MIT, ISC, Apache-2.0,
# BSD-3-Clause, 0BSD; from the npm registry). Without them (offline) the MCAP end-to-end test is
# skipped, saying so; nothing else needs them.
if [ ! -d scripts/mcap/node_modules ] || [ scripts/mcap/package-lock.json -nt scripts/mcap/node_modules ]; then
  (cd scripts/mcap && npm ci --no-audit --no-fund) ||
    echo "setup: npm ci in scripts/mcap failed: ros_mcap_import_calibrates will be skipped"
fi

[ "${1:-}" = "--no-build" ] && exit 0
werror=OFF
[ -n "${CI:-}" ] && werror=ON
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DRIGIDCAL_WERROR=$werror
cmake --build build -j"$(nproc)"
