#!/usr/bin/env bash
# Installs what is missing, builds, and runs the bundled spin-up example (extra arguments go to
# the example: try --help).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-dependencies.sh
scripts/build.sh
./build/examples/spinup/spinup "$@"
