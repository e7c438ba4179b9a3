#!/usr/bin/env bash
# Installs the Debian packages FlexBeam needs, if any is missing (needs root for apt-get).
set -euo pipefail
packages=(cmake g++ make libsimbody-dev libeigen3-dev libgtest-dev)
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
