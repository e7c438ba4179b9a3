#!/usr/bin/env bash
# What one derivative evaluation of the spin-up costs, part by part, in instructions: runs
# `spinup` (3 s simulated, the default model) under callgrind and prints the instructions per
# evaluation (per call of ReducedBeam::calcDynamics, one per beam and evaluation) of the beam
# subsystem's stages and their parts. Instruction counts, unlike perf's time samples, do not
# depend on the machine's load, so two builds compare exactly. Usage:
#   scripts/count-evaluation.sh [build dir (default build)] [extra spinup flags...]
# Needs valgrind (Debian: apt-get install valgrind). Run on demand; not part of the tests.
set -euo pipefail
build=${1:-build}
shift || true
command -v valgrind >/dev/null || { echo "valgrind not found (apt-get install valgrind)" >&2; exit 1; }
command -v callgrind_annotate >/dev/null || { echo "callgrind_annotate not found" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$work/out" "$build/examples/spinup/spinup" \
    --duration 3 --out "$work/spinup.csv" "$@" > /dev/null 2>&1
callgrind_annotate --inclusive=yes --threshold=100 "$work/out" > "$work/inclusive" 2>/dev/null
callgrind_annotate --inclusive=yes --tree=calling "$work/out" > "$work/tree" 2>/dev/null
python3 - "$work/inclusive" "$work/tree" <<'EOF'
import re, sys
inclusive = open(sys.argv[1]).read().split('\n')
calls = re.search(r'ReducedBeam::calcDynamics.*?\(([0-9,]+)x\)', open(sys.argv[2]).read())
evaluations = int(calls.group(1).replace(',', ''))
print(f"evaluations: {evaluations}; instructions per evaluation:")
parts = [
    ('System::Guts::realize(', 'the whole realization (Simbody, beam, reports)'),
    ('FlexibleBeamSubsystem::Guts::realizeSubsystemDynamicsImpl', 'beam subsystem, Dynamics stage'),
    ('BeamElement::linearize(', '  the beam linearization'),
    ('BeamElement::condenseModes', '    condensing the modes'),
    ('ReducedBeam::calcDynamics', '      the beam model (mass matrix, forces)'),
    ('BeamElement::calcElastic', '  elastic coordinates and rates (all callers)'),
    ('FlexibleBeamSubsystem::Guts::solveOnTree', '  the joint solve on the tree (coupling)'),
    ('TreeJointSolve::solve', '    its articulated-body recursion'),
    ('FlexibleBeamSubsystem::Guts::solveInMobilitySpace', '  the joint solve in mobility space'),
    ('SimbodyMatterSubsystem::multiplyByMInv', '    Simbody M^-1 products'),
    ('SimbodyMatterSubsystem::calcAccelerationIgnoringConstraints', '    Simbody acc0 solve'),
    ('FlexibleBeamSubsystem::Guts::realizeSubsystemAccelerationImpl', 'beam subsystem, Acceleration stage'),
]
for key, label in parts:
    line = next((l for l in inclusive if key in l), None)
    if line is None:
        print(f"{label:48s} {'-':>9s}")
        continue
    count = int(line.split()[0].replace(',', ''))
    print(f"{label:48s} {count / evaluations:9.0f}")
EOF
