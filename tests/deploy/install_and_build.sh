#!/usr/bin/env bash
# install_and_build.sh BUILD_DIR EXAMPLE_DIR WORK_DIR
# Installs BUILD_DIR with `cmake --install --prefix WORK_DIR/prefix`, then builds the example C
# program out of tree twice: with cc and the installed pkg-config file alone
# (WORK_DIR/pc/policy_client), and as a CMake project with find_package(usv)
# (WORK_DIR/cmake/policy_client). Nothing of the source tree but the example's file is used.
set -euo pipefail
build=$1 example=$2 work=$3
prefix=$work/prefix
rm -rf "$work"
mkdir -p "$work/pc"
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
test -f "$prefix/include/usv_policy.h"
pc_dir=$(dirname "$(find "$prefix" -name usvpolicy.pc | head -1)")
export PKG_CONFIG_PATH=$pc_dir
libdir=$(pkg-config --variable=libdir usvpolicy)
# -std=c99 -Wall -Werror -pedantic: the header is plain C
cc -std=c99 -Wall -Wextra -Werror -pedantic "$example/policy_client.c" -o "$work/pc/policy_client" \
  $(pkg-config --cflags --libs usvpolicy) -lm -Wl,-rpath,"$libdir"
cmake -S "$example" -B "$work/cmake" -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure.log"
cmake --build "$work/cmake" >"$work/build.log"
echo "installed $prefix; built $work/pc/policy_client and $work/cmake/policy_client"
