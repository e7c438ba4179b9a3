#!/usr/bin/env bash
# Installs the Debian packages FlexBeam needs, if any is missing (needs root for apt-get). With
# --test-tools, also what CI uses beyond the build: a virtual X server and the tools that capture
# and read a frame of simbody-visualizer (tests/visualizer_frame.sh), and doxygen (the docs
# target).
set -euo pipefail
packages=(cmake g++ make libsimbody-dev libeigen3-dev libgtest-dev)
if [ "${1:-}" = "--test-tools" ]; then
  packages+=(xvfb x11-apps x11-utils netpbm libgl1-mesa-dri doxygen)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  apt-get install -y "${missing[@]}"
fi
