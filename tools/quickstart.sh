#!/usr/bin/env bash
# One-command set-up on a fresh Debian 12 machine (README: quick start).
#   tools/quickstart.sh run    install what is missing, build, run the main job
#   tools/quickstart.sh test   install what is missing, build, run every test, then the fast
#                              tests again in the sanitizer build (docs/reliability.md)
# .ci/run calls `tools/quickstart.sh test`: CI and a developer take the same path. The teleop
# tests start their own Xvfb when DISPLAY is unset (tests/support/virtual_display.hpp).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."

readonly packages=(
  cmake ninja-build g++ pkg-config clang-format
  libeigen3-dev libfcl-dev libccd-dev libbox2d-dev
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev libgtest-dev libgmock-dev
  libcairo2-dev fonts-dejavu-core
  libsdl2-dev xvfb
  libonnx-dev libprotobuf-dev  # usv export --onnx (docs/deployment.md)
  pybind11-dev python3-dev python3-numpy python3-pytest  # the optional Python module (docs/python.md)
  clang libclang-rt-14-dev libomp-14-dev  # the asan preset and the fuzzers (docs/reliability.md)
  openmpi-bin libopenmpi-dev  # optional: training and sweeps over MPI ranks (docs/distributed.md)
  # optional: usv_policy_node and usv sil on Debian's ROS 1 (docs/deployment.md#ros-node); rosbag's
  # headers reach ROS 2's pluginlib, class_loader, rcpputils, rcutils and ament_index_cpp
  libroscpp-dev libmessage-filters-dev librosbag-storage-dev python3-rosmaster python3-roslaunch
  libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev libdiagnostic-msgs-dev
  libros-rosgraph-msgs-dev libstd-msgs-dev pluginlib-dev libclass-loader-dev librcpputils-dev
  librcutils-dev libament-index-cpp-dev
)

install_missing() {
  local missing=()
  for package in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$package")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "quickstart: installing ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}"
}

build() {
  cmake --preset release >/dev/null
  cmake --build --preset release -j "$(nproc)"
}

# ASan + UBSan with assertions, built with clang so the libFuzzer harnesses share it; its test
# preset leaves out the learning tests, which the release build runs.
build_sanitized() {
  cmake --preset asan >/dev/null
  cmake --build --preset asan -j "$(nproc)"
}

case "${1:-}" in
  run)
    install_missing
    build
    # The main job: the paper's curriculum (Sec. 4.2) with demonstrations, then the 100-episode
    # test of its policy on phase 2 (docs/learner.md)
    build/usv train --curriculum paper --out runs/curriculum
    build/usv eval --scenario phase2 --policy runs/curriculum/policy.usvpol --episodes 100 --seed 1
    ;;
  test)
    install_missing
    build
    # the ROS packages are installed above, so a missing node is a build that did not find them
    [ -x build/usv_policy_node ] || {
      echo "quickstart: build/usv_policy_node was not built (cmake found no ROS 1)" >&2
      exit 1
    }
    ctest --preset release -j "$(nproc)"
    build_sanitized
    ctest --preset asan -j "$(nproc)"
    ;;
  *)
    echo "usage: tools/quickstart.sh run|test" >&2
    exit 2
    ;;
esac
