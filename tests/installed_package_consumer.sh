#!/usr/bin/env bash
# Installs the build into a temporary prefix, then builds and runs a client project outside the
# source tree with find_package(FlexBeam), in CMake's Release mode (which defines NDEBUG: the
# package must cope with it).
set -euo pipefail
build_dir=$1 source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" > /dev/null
cp -r "$source_dir/examples/consumer" "$work/consumer"
cmake -S "$work/consumer" -B "$work/consumer/build" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" > /dev/null
cmake --build "$work/consumer/build" -j2 > /dev/null
LD_LIBRARY_PATH="$work/prefix/lib:${LD_LIBRARY_PATH:-}" "$work/consumer/build/quickstart"
