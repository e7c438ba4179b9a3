#!/usr/bin/env bash
# The examples' command lines: exact output formats, clear failures for bad flags and unwritable
# outputs, exit statuses, and no half-written CSV. Usage: examples_cli.sh <build dir>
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
[ "$(head -1 s.csv)" = "t,tip_transverse_m,tip_axial_m,theta_rad,root_moment_Nm" ] || fail "spinup CSV header"
[ "$(wc -l < s.csv)" -eq 52 ] || fail "spinup CSV rows: $(wc -l < s.csv), expected 52"
"$bin/spinup/spinup" --duration 0.1 > /dev/null && [ -f spinup.csv ] ||
  fail "spinup default output spinup.csv in the working directory"
"$bin/spinup/spinup" --help | grep -q -- '--visualize' || fail "spinup --help lists the flags"
# --axial: the default is the inextensible axis; dynamic is the paper's model.
"$bin/spinup/spinup" --duration 0.1 --out a.csv | head -1 | grep -q "inextensible axis" ||
  fail "spinup's default is not the inextensible axis"
"$bin/spinup/spinup" --duration 0.1 --axial dynamic --out a.csv | head -1 | grep -q "dynamic axial" ||
  fail "spinup --axial dynamic"
# --basis cantilever: the last beam's modes alone; at least one.
"$bin/spinup/spinup" --duration 0.1 --basis cantilever --out a.csv | head -1 |
  grep -q "cantilever modes" || fail "spinup --basis cantilever"
if err=$("$bin/spinup/spinup" --basis cantilever --modes 0 2>&1 > /dev/null); then
  fail "spinup --basis cantilever --modes 0 succeeded"
fi
echo "$err" | grep -q -- "--modes" || fail "spinup --basis cantilever --modes 0: $err"
# --field-order beyond 2: one beam in cantilever modes; otherwise a usage error (exit 2).
"$bin/spinup/spinup" --duration 0.1 --basis cantilever --modes 3 --field-order 4 --out a.csv |
  head -1 | grep -q "field order 4" || fail "spinup --field-order 4"
err=$("$bin/spinup/spinup" --field-order 4 --basis free-tip --out a.csv 2>&1 > /dev/null)
[ $? -eq 2 ] || fail "spinup --field-order 4 --basis free-tip: not a usage error"
echo "$err" | grep -q -- "--basis auto or cantilever" ||
  fail "spinup --field-order 4 --basis free-tip: message does not name the basis: $err"
# The defaults are the library's recommended model: one beam in cantilever modes, field order 3.
"$bin/spinup/spinup" --duration 0.1 --out a.csv | head -1 |
  grep -q "cantilever modes, planar, inextensible axis, field order 3, 2 lowest modes" ||
  fail "spinup's default is not the library's: $("$bin/spinup/spinup" --duration 0.1 --out a.csv | head -1)"
"$bin/spinup/spinup" --duration 0.1 --beams 2 --out a.csv | head -1 | grep -q "field order 2" ||
  fail "spinup --beams 2 is not of second order"
"$bin/spinup/spinup" --help | grep -q -- "--modes N .* or auto (default auto" ||
  fail "spinup --help does not show --modes' automatic default"
"$bin/spinup/spinup" --duration 0.1 --modes auto --field-order auto --out a.csv > /dev/null ||
  fail "spinup --modes auto --field-order auto"
if err=$("$bin/spinup/spinup" --linear --field-order 3 2>&1 > /dev/null); then
  fail "spinup --linear --field-order 3 succeeded"
fi
echo "$err" | grep -q -- "--linear" || fail "spinup --linear --field-order 3: $err"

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

# Every flag of every example and of the benchmark, with bad values: exit status 2 (bad command
# line), a message naming the flag, and no output file written.
sweep() {  # program, flag, bad values...
  local program=$1 flag=$2
  shift 2
  local value
  for value in "$@"; do
    rm -f out.csv
    local err status
    err=$("$program" "$flag" "$value" --out out.csv 2>&1 > /dev/null)
    status=$?
    [ "$status" -eq 2 ] || fail "$(basename "$program") $flag '$value': exit $status, expected 2"
    echo "$err" | grep -q -- "$flag" || fail "$(basename "$program") $flag '$value': message does not name $flag: $err"
    [ ! -e out.csv ] || fail "$(basename "$program") $flag '$value' wrote its output"
  done
}
numbers="x '' nan inf -inf 1e999 1e-999 0x 1,2 ' 1'"
counts="-1 1.5 4294967298 99999999999999999999 1e3"
spinup="$bin/spinup/spinup"
eval sweep "$spinup" --beams 0 101 $counts $numbers
eval sweep "$spinup" --modes 21 $counts $numbers
eval sweep "$spinup" --E 0 -1 1e-300 1e300 $numbers
eval sweep "$spinup" --omega 1e6 -1e6 $numbers
eval sweep "$spinup" --T 0 -1 1e300 $numbers
eval sweep "$spinup" --duration 0 -1 3e7 1e300 $numbers
eval sweep "$spinup" --accuracy 0 1 2 1e-300 $numbers
eval sweep "$spinup" --stiffness-damping -1 2 $numbers
sweep "$spinup" --axial stretchy "" DYNAMIC
sweep "$spinup" --integrator euler "" RKMERSON
princeton="$bin/princeton/princeton"
eval sweep "$princeton" --beams 0 51 "1," ",1" "1,,2" "1,x" "" $counts
eval sweep "$princeton" --modes 13 $counts $numbers
sweep "$princeton" --axial stretchy "" DYNAMIC
campbell="$bin/campbell/campbell"
eval sweep "$campbell" --beams 0 51 $counts $numbers
eval sweep "$campbell" --modes 1 21 $counts $numbers
eval sweep "$campbell" --elements 1 201 $counts $numbers
eval sweep "$bin/flexible_arm/flexible_arm" --duration 0 -1 3e7 1e300 $numbers
rotor="$bin/rotor/rotor"
eval sweep "$rotor" --beams 0 51 $counts $numbers
eval sweep "$rotor" --modes 0 21 $counts $numbers
eval sweep "$rotor" --precone 30 -30 $numbers
eval sweep "$rotor" --omega 1e3 $numbers
eval sweep "$rotor" --T 0 -1 $numbers
sweep "$rotor" --table /nonexistent/blade.csv "" . /
# rotor: the CSV headers, the summary and the Campbell table; a bad table row names its line.
"$rotor" --duration 0.2 --modes 1 --torsion-modes 0 --elements 4 --out r.csv --campbell-out rc.csv > r.txt ||
  fail "rotor exited $?"
[ "$(head -1 r.csv)" = "t,hub_angle_rad,hub_rate_rad_s,tip_flap_m,tip_lag_m,tip_twist_rad,root_torsion_Nm,root_flap_moment_Nm,root_lag_moment_Nm,root_axial_force_N,hub_torque_Nm,energy_J" ] ||
  fail "rotor CSV header"
[ "$(head -1 rc.csv)" = "spin_rad_s,family,mode,frequency_rad_s" ] || fail "rotor Campbell CSV header"
grep -q "^spin-up to" r.txt && grep -q "flap1" r.txt || fail "rotor summary: $(cat r.txt)"
printf 'x,axialStiffness,torsionalStiffness,bendingStiffness2,bendingStiffness3,massPerLength\n0,1,1,1,1,1\n1,1,1,-1,1,1\n' > bad.csv
err=$("$rotor" --table bad.csv --out r2.csv --campbell-out rc2.csv 2>&1 > /dev/null)
status=$?
[ "$status" -eq 1 ] || fail "rotor with a bad table: exit $status, expected 1"
echo "$err" | grep -q "bad.csv line 3" && echo "$err" | grep -q "bendingStiffness2" ||
  fail "rotor with a bad table: message does not name the line and column: $err"
[ ! -e r2.csv ] && [ ! -e rc2.csv ] || fail "rotor with a bad table wrote its outputs" 
# Two outputs naming one file (the same path, through "./", a linked directory or a linked file):
# exit 2 before any work, naming both flags, and nothing written (they used to interleave in
# one garbled file).
mkdir -p real && ln -sfn real linked && echo "earlier" > real/kept.csv && ln -sf kept.csv real/alias.csv
for pair in "same.csv same.csv" "./same.csv same.csv" "linked/x.csv real/x.csv" \
            "real/alias.csv real/kept.csv"; do
  read -r first second <<< "$pair"
  err=$("$rotor" --out "$first" --campbell-out "$second" 2>&1 > /dev/null)
  status=$?
  [ "$status" -eq 2 ] || fail "rotor --out $first --campbell-out $second: exit $status, expected 2"
  echo "$err" | grep -q -- "--out" && echo "$err" | grep -q -- "--campbell-out" ||
    fail "rotor --out $first --campbell-out $second: message does not name both flags: $err"
done
[ ! -e same.csv ] && [ ! -e real/x.csv ] && [ "$(cat real/kept.csv)" = "earlier" ] ||
  fail "rotor with one file for both outputs wrote it"
# More modes than the elements carry: exit 2 naming the flags (it used to be a run failure
# naming ReductionOptions.modesPerFamily); the fewest elements that carry them are accepted.
for args in "$campbell --elements 2 --modes 20" "$campbell --elements 3 --torsion-modes 3" \
            "$rotor --elements 4 --modes 7" "$rotor --elements 4 --torsion-modes 4"; do
  rm -f out.csv
  # shellcheck disable=SC2086
  err=$($args --out out.csv 2>&1 > /dev/null)
  status=$?
  [ "$status" -eq 2 ] || fail "$(basename "${args%% *}") ${args#* }: exit $status, expected 2"
  echo "$err" | grep -q -- "--elements" && echo "$err" | grep -q -- "--modes" ||
    fail "$(basename "${args%% *}") ${args#* }: message does not name the flags: $err"
  [ ! -e out.csv ] || fail "$(basename "${args%% *}") ${args#* } wrote its output"
done
"$campbell" --elements 3 --modes 4 --torsion-modes 2 --out out.csv > /dev/null ||
  fail "campbell --elements 3 --modes 4 --torsion-modes 2 (enough elements) exited $?"
# --out itself: empty, a directory, a missing directory.
for program in "$spinup" "$princeton" "$campbell" "$bin/flexible_arm/flexible_arm" "$rotor"; do
  for out in "" . /nonexistent-dir/x.csv; do
    err=$("$program" --out "$out" 2>&1 > /dev/null)
    status=$?
    [ "$status" -eq 2 ] || fail "$(basename "$program") --out '$out': exit $status, expected 2"
    echo "$err" | grep -q -- "--out" || fail "$(basename "$program") --out '$out': message does not name --out: $err"
  done
done
benchmark="$bin/../benchmarks/spinup_benchmark"
for args in "--runs 0" "--runs x" "--budget -1" "--max-segments 4" "--spatial-max-segments 8" \
            "--section everything" "--bogus 1"; do
  # shellcheck disable=SC2086
  err=$("$benchmark" $args 2>&1 > /dev/null)
  status=$?
  [ "$status" -eq 2 ] || fail "spinup_benchmark $args: exit $status, expected 2"
  echo "$err" | grep -q -- "${args%% *}" || fail "spinup_benchmark $args: message does not name the flag: $err"
done

# Exit status 1 when a run diverges (the linear model above its first bending frequency), with
# the reason on stderr; a failed run writes nothing: the earlier file stays (it used to be
# replaced by the diverged run's rows, and "wrote" printed).
echo "earlier result" > lin.csv
err=$("$spinup" --linear --duration 12 --out lin.csv 2>&1 > lin.txt)
status=$?
[ "$status" -eq 1 ] || fail "spinup --linear (diverges): exit $status, expected 1"
echo "$err" | grep -q "diverged" || fail "spinup --linear: stderr does not say it diverged: $err"
[ "$(cat lin.csv)" = "earlier result" ] || fail "spinup --linear (diverges) replaced lin.csv"
grep -q "^wrote" lin.txt && fail "spinup --linear (diverges) says it wrote its output"

# The validity monitor does not cry wolf: the flexible arm stays far inside the range on every
# accepted state (its integrator's first, rejected trial step does not).
err=$("$bin/flexible_arm/flexible_arm" --duration 0.2 --out arm.csv 2>&1 > /dev/null) ||
  fail "flexible_arm short run exited $?"
echo "$err" | grep -q "warning" && fail "flexible_arm warned inside its validity range: $err"

# --visualize without a display fails at once with a clear message (it used to hang).
for program in "$spinup" "$bin/flexible_arm/flexible_arm"; do
  err=$(DISPLAY= WAYLAND_DISPLAY= timeout 30 "$program" --visualize --duration 0.1 --out viz.csv 2>&1 > /dev/null)
  status=$?
  [ "$status" -eq 1 ] || fail "$(basename "$program") --visualize without a display: exit $status, expected 1"
  echo "$err" | grep -q "DISPLAY" || fail "$(basename "$program") --visualize without a display: $err"
done

# A visualized run piped into another program ends with the program, its window closed: the
# simbody-visualizer child used to keep the pipe open (and its window up) after the program
# exited, so `... | tail` waited until the window was closed by hand. Needs Xvfb; not in a
# sanitizer build (as visualizer_frame: LeakSanitizer's report at exit would be the last line).
if command -v Xvfb > /dev/null && ! ldd "$bin/flexible_arm/flexible_arm" 2> /dev/null | grep -q libasan; then
  Xvfb -displayfd 3 -screen 0 640x480x24 -nolisten tcp 3> xvfb.display > xvfb.log 2>&1 &
  xvfb=$!
  for _ in $(seq 100); do [ -s xvfb.display ] && break; sleep 0.1; done
  display=:$(head -1 xvfb.display)
  start=$(date +%s)
  # The timeout ends the whole pipeline, a visualizer left behind included.
  last=$(DISPLAY=$display timeout 60 bash -c "'$bin/flexible_arm/flexible_arm' --visualize \
           --duration 1 --out viz.csv 2>&1 | tail -1")
  [ $(( $(date +%s) - start )) -lt 50 ] || fail "flexible_arm --visualize | tail: the pipe stayed open"
  echo "$last" | grep -q "wrote viz.csv" || fail "flexible_arm --visualize | tail: '$last'"
  if command -v xwininfo > /dev/null; then
    sleep 0.5
    DISPLAY=$display xwininfo -root -tree | grep -q '"Simbody' &&
      fail "flexible_arm --visualize: the visualizer window outlived the program"
  fi
  # The same when the program is ended by a signal: the window and the pipe end with it.
  mkfifo viz.fifo
  cat viz.fifo > viz.log &
  reader=$!
  DISPLAY=$display "$bin/flexible_arm/flexible_arm" --visualize --duration 1000 --out viz.csv \
    > viz.fifo 2>&1 &
  arm=$!
  for _ in $(seq 120); do
    DISPLAY=$display xwininfo -root -tree 2> /dev/null | grep -q '"Simbody' && break
    sleep 0.25
  done
  kill -TERM "$arm" 2> /dev/null || fail "flexible_arm --visualize ended before SIGTERM: $(cat viz.log)"
  wait "$arm" 2> /dev/null
  for _ in $(seq 40); do kill -0 "$reader" 2> /dev/null || break; sleep 0.25; done
  kill -0 "$reader" 2> /dev/null &&
    fail "flexible_arm --visualize ended by SIGTERM: the visualizer kept its output pipe open"
  if command -v xwininfo > /dev/null; then
    DISPLAY=$display xwininfo -root -tree | grep -q '"Simbody' &&
      fail "flexible_arm --visualize ended by SIGTERM: the visualizer window outlived it"
  fi
  kill "$reader" 2> /dev/null
  kill "$xvfb"
  wait "$xvfb" 2> /dev/null
else
  echo "examples_cli: no Xvfb or a sanitizer build: the end of a visualized run is not checked"
fi

# A run stopped by a signal leaves no .partial file behind, and the signal still ends it
# (SIGUSR1 and SIGUSR2 used to leave the file).
for signal in TERM USR1 USR2 ALRM; do
  rm -f sig.csv.partial
  "$spinup" --duration 100000 --out sig.csv > /dev/null 2>&1 &
  pid=$!
  for _ in $(seq 50); do [ -e sig.csv.partial ] && break; sleep 0.1; done
  [ -e sig.csv.partial ] || fail "spinup did not start writing sig.csv.partial"
  kill -"$signal" "$pid"
  wait "$pid" 2> /dev/null
  status=$?
  [ "$status" -eq $(( 128 + $(kill -l "$signal") )) ] ||
    fail "SIG$signal did not end spinup as it would have: exit $status"
  [ ! -e sig.csv.partial ] || fail "SIG$signal left sig.csv.partial behind"
  [ ! -e sig.csv ] || fail "SIG$signal left an incomplete sig.csv"
done
# A signal the caller ignores stays ignored (SIGHUP under nohup used to end the run).
( trap '' HUP; exec "$spinup" --duration 100000 --out hup.csv > /dev/null 2>&1 ) &
pid=$!
for _ in $(seq 50); do [ -e hup.csv.partial ] && break; sleep 0.1; done
kill -HUP "$pid"
sleep 0.5
kill -0 "$pid" 2> /dev/null || fail "an ignored SIGHUP ended spinup"
kill -TERM "$pid" 2> /dev/null
wait "$pid" 2> /dev/null

ls ./*.partial > /dev/null 2>&1 && fail "a .partial file was left behind"
[ "$failures" -eq 0 ] && echo "examples_cli: all checks passed"
exit "$failures"
