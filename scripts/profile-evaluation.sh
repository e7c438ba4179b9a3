#!/usr/bin/env bash
# Where one derivative evaluation of the spin-up goes: records `spinup` (4 s simulated, the
# default model) with perf's DWARF call graphs and prints the inclusive shares of the realization
# (System::Guts::realize), the beam subsystem's Dynamics stage, and within it the beams'
# linearizations (the beam) and the joint solve (the coupling). Usage:
#   scripts/profile-evaluation.sh [build dir (default build)] [extra spinup flags...]
# Needs perf (Debian: apt-get install linux-perf). Run on demand; not part of the tests.
set -euo pipefail
build=${1:-build}
shift || true
command -v perf >/dev/null || { echo "perf not found (apt-get install linux-perf)" >&2; exit 1; }
data=$(mktemp) csv=$(mktemp -d)
trap 'rm -rf "$data" "$csv"' EXIT
perf record -q --call-graph dwarf -o "$data" "$build/examples/spinup/spinup" --duration 4 \
    --out "$csv/spinup.csv" "$@" > /dev/null 2>&1
perf report -i "$data" --children --sort symbol -g none 2>/dev/null |
    awk '$3 == "[.]" && $4 ~ /^(SimTK::System::Guts::realize|flexbeam::FlexibleBeamSubsystem::Guts::(realizeSubsystemDynamicsImpl|solveOnTree|solveInMobilitySpace|solveByProbes|calcInterfaceResponse)|flexbeam::internal::TreeJointSolve::solve|flexbeam::internal::BeamElement::linearize|SimTK::SimbodyMatterSubsystem::(calcAcceleration|calcAccelerationIgnoringConstraints|multiplyByMInv))$/ {print $1, $4}'
