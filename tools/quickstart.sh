#!/usr/bin/env bash
# One-command set-up on a fresh Debian 12 machine (README: quick start).
#   tools/quickstart.sh run    install what is missing, build, run the main job
#   tools/quickstart.sh test   install what is missing, build, run every test
# .ci/run calls `tools/quickstart.sh test`: CI and a developer take the same path (Xvfb included).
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

# The teleop tests open real X windows (tests/tools/viewer/teleop_cli_test.cpp). Without a
# display, start a virtual one (Xvfb picks a free display number) for the tests, stopped on exit.
start_display() {
  [ -n "${DISPLAY:-}" ] && return 0
  xvfb_number_file=$(mktemp)
  Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>"$xvfb_number_file" >/dev/null 2>&1 &
  xvfb_pid=$!
  trap 'kill "$xvfb_pid" 2>/dev/null || true; rm -f "$xvfb_number_file"' EXIT
  for _ in $(seq 100); do
    [ -s "$xvfb_number_file" ] && break
    kill -0 "$xvfb_pid" 2>/dev/null || break
    sleep 0.1
  done
  if [ ! -s "$xvfb_number_file" ]; then
    echo "quickstart: Xvfb did not start" >&2
    return 1
  fi
  export DISPLAY=":$(head -n 1 "$xvfb_number_file")"
  echo "quickstart: the tests use Xvfb on $DISPLAY"
}

build() {
  cmake --preset release >/dev/null
  cmake --build --preset release -j "$(nproc)"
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
    start_display
    ctest --preset release -j "$(nproc)"
    ;;
  *)
    echo "usage: tools/quickstart.sh run|test" >&2
    exit 2
    ;;
esac
