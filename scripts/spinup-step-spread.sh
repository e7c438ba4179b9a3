#!/usr/bin/env bash
# How many integrator steps the spin-up takes, as a spread rather than one number: runs the
# built `spinup` at 31 accuracies spread over +-5 % around the given one (default 1e-6) and prints
# the fewest, the median and the most steps, and the peaks' spread. An explicit integrator whose
# step is held by the model's fastest vibration (RK Merson's stability bound, docs/simbody.md
# §3.5) takes a step count that changes by tens of percent with the accuracy's last digits: a
# single run's count is one draw from this spread. Usage:
#   scripts/spinup-step-spread.sh [build dir (default build)] [accuracy] [extra spinup flags...]
# Run on demand (about 20 s for the default model); not part of the tests.
set -euo pipefail
build=${1:-build}
accuracy=${2:-1e-6}
shift 2 || shift $# || true
spinup="$build/examples/spinup/spinup"
[ -x "$spinup" ] || { echo "no $spinup: build first (scripts/build.sh)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for i in $(seq -15 15); do
    a=$(awk -v a="$accuracy" -v i="$i" 'BEGIN { printf "%.6e", a * (1 + i / 300) }')
    "$spinup" --accuracy "$a" --out "$work/spinup.csv" "$@" > "$work/out" 2>&1 ||
        { cat "$work/out" >&2; exit 1; }
    steps=$(grep -oE '[0-9]+ integrator steps' "$work/out" | cut -d' ' -f1)
    peak=$(grep -oE 'max_tip_deflection_m=[-0-9.e]+' "$work/out" | cut -d= -f2)
    echo "$steps $peak"
done > "$work/runs"
sort -n "$work/runs" | awk -v a="$accuracy" '
    { steps[NR] = $1; peak = $2; if (NR == 1 || peak < lo) lo = peak; if (NR == 1 || peak > hi) hi = peak }
    END { printf "accuracy %s +-5 %%, %d runs: steps fewest %d, median %d, most %d; peak from %s to %s m\n",
                 a, NR, steps[1], steps[int((NR + 1) / 2)], steps[NR], lo, hi }'
