#!/usr/bin/env bash
# How much of the headline bands' runs is CPodes's difference-quotient Jacobian: runs
# `spinup_benchmark --section evaluations` (the rows that decide the published bands, each at
# 0.95, 1 and 1.05 times its accuracy) under callgrind, dumping the counts after each run, and
# prints per run its steps, its derivative evaluations (Simbody's
# realizations, Integrator::getNumRealizations, Jacobians included), how many Jacobians CPodes
# formed (each one evaluation per state: Simbody 3.7's CPodesIntegrator gives CPodes no
# Jacobian of its own), the evaluations they took and the share of the run's instructions spent
# in them. Call counts and instructions do not depend on the machine's load. Usage:
#   scripts/count-jacobians.sh [build dir (default build)] [extra spinup_benchmark flags...]
# Needs valgrind (Debian: apt-get install valgrind); about 6 minutes. Run on demand; not part of
# the tests.
set -euo pipefail
build=${1:-build}
shift || true
benchmark="$build/benchmarks/spinup_benchmark"
[ -x "$benchmark" ] || { echo "no $benchmark: build first (scripts/build.sh)" >&2; exit 1; }
for tool in valgrind callgrind_annotate python3; do
    command -v "$tool" >/dev/null ||
        { echo "$tool not found (Debian: apt-get install valgrind)" >&2; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# One dump after each run (runCountedCase), numbered in the order the section runs them: out.1
# also holds the program's start, and each later one the printing of the run before (neither
# forms a Jacobian); the dump at exit is the file without a number. (--toggle-collect would
# leave those out, but then callgrind 3.19 makes no --dump-after dumps.)
valgrind --tool=callgrind --callgrind-out-file="$work/out" --dump-after='*runCountedCase*' \
    "$benchmark" --section evaluations "$@" \
    > "$work/table" 2> "$work/valgrind.log" || { cat "$work/valgrind.log" >&2; exit 1; }
for dump in "$work"/out.*; do
    callgrind_annotate --tree=caller --threshold=100 "$dump" > "$dump.tree" 2> "$dump.log" ||
        { echo "callgrind_annotate failed on $dump:" >&2; cat "$dump.log" >&2; exit 1; }
done
python3 - "$work" <<'EOF'
import glob, os, re, sys
work = sys.argv[1]
table = [l for l in open(os.path.join(work, 'table')).read().split('\n') if l.strip()]
header = next(i for i, l in enumerate(table) if l.startswith('model'))
rows = table[header + 1:]
def number(text):
    return int(text.replace(',', ''))
def calls_and_cost(tree, name):
    """Calls of the function whose name contains `name` and its inclusive instructions: the sum
    over its callers' edges ('<' lines above its '*' line in callgrind_annotate --tree=caller)."""
    calls = cost = 0
    block = []
    for line in tree:
        if '  < ' in line:
            block.append(line)
            continue
        if '  *  ' in line and name in line:
            for edge in block:
                cost += number(edge.split()[0])
                calls += number(re.search(r'\(([0-9,]+)x\)', edge).group(1))
        block = []
    return calls, cost
dumps = sorted(glob.glob(os.path.join(work, 'out.*[0-9]')), key=lambda p: int(p.rsplit('.', 1)[1]))
if len(dumps) != len(rows):
    sys.exit(f"count-jacobians: {len(dumps)} callgrind dumps for {len(rows)} runs")
print(f"{'run':93s} {'states':>6s} {'steps':>6s} {'evaluations':>11s} {'jacobians':>9s} "
      f"{'in_jacobians':>12s} {'instr_in_jac_%':>14s}")
for row, dump in zip(rows, dumps):
    tree = open(dump + '.tree').read().split('\n')
    total = number(next(l for l in tree if 'PROGRAM TOTALS' in l).split()[0])
    fields = row.split()
    states, steps, evaluations = int(fields[-4]), int(fields[-3]), int(fields[-2])
    name = ' '.join(fields[:-4])
    jacobians, jacobian_cost = calls_and_cost(tree, 'cpDlsDenseDQJacExpl')
    in_jacobians = jacobians * states
    # A CPodes run forms at least one Jacobian; none found means the symbol was not seen.
    if ('cpodes' in name and jacobians == 0) or in_jacobians > evaluations:
        sys.exit(f"count-jacobians: {jacobians} Jacobians counted for '{name}' "
                 f"({evaluations} evaluations): is cpDlsDenseDQJacExpl still CPodes's name?")
    print(f"{name:93s} {states:6d} {steps:6d} {evaluations:11d} {jacobians:9d} "
          f"{in_jacobians:12d} {100 * jacobian_cost / total:14.1f}")
print("evaluations: Simbody's realizations, Jacobians included; in_jacobians: jacobians x "
      "states, the evaluations CPodes spent on them; instr_in_jac_%: the share of the run's "
      "instructions inside them.")
EOF
