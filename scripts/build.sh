#!/usr/bin/env bash
# Configures and builds FlexBeam in ./build (warnings are errors), or, with --sanitize, in
# ./build-sanitize with AddressSanitizer and UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=build
options=(-DFLEXBEAM_WARNINGS_AS_ERRORS=ON)
if [ "${1:-}" = "--sanitize" ]; then
  build_dir=build-sanitize
  # -O1 without debug information: the sanitized build stays quick to compile and to run.
  options+=(-DFLEXBEAM_SANITIZE=ON -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE=-O1)
fi
cmake -S . -B "$build_dir" "${options[@]}"
cmake --build "$build_dir" -j"$(nproc)"
