#!/usr/bin/env bash
# Configures and builds FlexBeam in ./build (warnings are errors), or, with --sanitize, in
# ./build-sanitize with AddressSanitizer and UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=build
options=(-DFLEXBEAM_WARNINGS_AS_ERRORS=ON)
if [ "${1:-}" = "--sanitize" ]; then
  build_dir=build-sanitize
  options+=(-DFLEXBEAM_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo)
fi
cmake -S . -B "$build_dir" "${options[@]}"
cmake --build "$build_dir" -j"$(nproc)"
