#!/usr/bin/env bash
# The examples' command lines (issue #4): exact output formats, clear failures for bad flags and
# unwritable outputs, and no half-written CSV. Usage: examples_cli.sh <build dir>
set -u
bin="$(cd "$1" && pwd)/examples"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# spinup: a short run writes the CSV header and ends with the exact summary line.
out=$("$bin/spinup/spinup" --duration 0.5 --out s.csv) || fail "spinup short run exited $?"
echo "$out" | tail -1 | grep -Eq '^max_tip_deflection_m=-?[0-9.e+-]+ at_t_s=[0-9.]+$' ||
  fail "spinup's last line: '$(echo "$out" | tail -1)'"
[ "$(head -1 s.csv)" = "t,tip_transverse_m,tip_axial_m,theta_rad" ] || fail "spinup CSV header"
[ "$(wc -l < s.csv)" -eq 52 ] || fail "spinup CSV rows: $(wc -l < s.csv), expected 52"
"$bin/spinup/spinup" --duration 0.1 > /dev/null && [ -f spinup.csv ] ||
  fail "spinup default output spinup.csv in the working directory"
"$bin/spinup/spinup" --help | grep -q -- '--visualize' || fail "spinup --help lists the flags"
# --axial: the default is the inextensible axis; dynamic is the paper's model.
"$bin/spinup/spinup" --duration 0.1 --out a.csv | head -1 | grep -q "inextensible axis" ||
  fail "spinup's default is not the inextensible axis"
"$bin/spinup/spinup" --duration 0.1 --axial dynamic --out a.csv | head -1 | grep -q "dynamic axial" ||
  fail "spinup --axial dynamic"

# Bad flags: a message naming the flag and a non-zero exit.
for args in "--beams 0" "--modes x" "--E -1" "--bogus" "--integrator euler" "--accuracy 0" \
            "--stiffness-damping -1" "--axial stretchy"; do
  # shellcheck disable=SC2086
  if err=$("$bin/spinup/spinup" $args 2>&1 > /dev/null); then fail "spinup $args succeeded"; fi
  flag=${args%% *}
  echo "$err" | grep -q -- "$flag" || fail "spinup $args: message does not name $flag: $err"
done

# An unwritable output fails at once, before simulating, and leaves nothing behind: asked for
# an hour of simulated time (minutes of work), it must still return within seconds.
start=$(date +%s)
if timeout 60 "$bin/spinup/spinup" --duration 3600 --out /nonexistent-dir/s.csv > /dev/null 2>&1; then
  fail "spinup wrote to an unwritable path"
fi
[ $(( $(date +%s) - start )) -lt 10 ] || fail "spinup simulated before failing on the output path"
[ ! -e /nonexistent-dir ] || fail "spinup created the missing directory"

# campbell: the CSV header and the table; --beams is accepted.
"$bin/campbell/campbell" --beams 2 --modes 2 --elements 6 --out c.csv > c.txt ||
  fail "campbell exited $?"
[ "$(head -1 c.csv)" = "spin_rad_s,delta,mode,direction,frequency_rad_s,lambda" ] ||
  fail "campbell CSV header"
grep -q ',1,flap,' c.csv && grep -q ',1,lag,' c.csv || fail "campbell CSV directions"
if "$bin/campbell/campbell" --beams 0 > /dev/null 2>&1; then fail "campbell --beams 0 succeeded"; fi
if "$bin/campbell/campbell" --out /nonexistent-dir/c.csv > /dev/null 2>&1; then
  fail "campbell wrote to an unwritable path"
fi

# princeton: bad flags and unwritable outputs fail before solving.
if "$bin/princeton/princeton" --beams 0 > /dev/null 2>&1; then fail "princeton --beams 0 succeeded"; fi
start=$(date +%s)
if timeout 60 "$bin/princeton/princeton" --out /nonexistent-dir/p.csv > /dev/null 2>&1; then
  fail "princeton wrote to an unwritable path"
fi
[ $(( $(date +%s) - start )) -lt 10 ] || fail "princeton solved before failing on the output path"

ls ./*.partial > /dev/null 2>&1 && fail "a .partial file was left behind"
[ "$failures" -eq 0 ] && echo "examples_cli: all checks passed"
exit "$failures"
