#!/usr/bin/env bash
# Renders one frame of the spin-up beam near its peak deflection (t = 6.8 s) in
# simbody-visualizer on a virtual X server and writes the window as a PNG.
# Usage: render-spinup-frame.sh [build dir (default build)] [output (default docs/visualizer-spinup.png)]
# Needs Xvfb, xwd, xwininfo and netpbm (scripts/install-dependencies.sh --test-tools).
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(cd "${1:-build}" && pwd)
out=${2:-docs/visualizer-spinup.png}
for tool in Xvfb xwd xwininfo xwdtopnm pnmtopng; do
  command -v "$tool" > /dev/null || { echo "render-spinup-frame: $tool is missing" >&2; exit 77; }
done
work=$(mktemp -d)
display=:$(( 90 + RANDOM % 500 ))
Xvfb "$display" -screen 0 1024x768x24 -nolisten tcp > "$work/xvfb.log" 2>&1 &
xvfb=$!
# simbody-visualizer ends with the program it draws for: the frame is captured while the
# program holds its last frame on screen.
cleanup() {
  kill "$xvfb" 2> /dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
sleep 1
# The run is drawn in real time (6.8 s); --hold keeps its last frame on screen for 4 s more, and
# the capture falls in them.
DISPLAY=$display "$build/examples/spinup/spinup" --visualize --duration 6.8 --hold 4 \
  --out "$work/spinup.csv" > "$work/spinup.log" 2>&1 &
spinup_pid=$!
window=
for _ in $(seq 120); do
  window=$(DISPLAY=$display xwininfo -root -tree | awk '/"Simbody [^"]*: spinup"/ {print $1; exit}')
  [ -n "$window" ] && break
  kill -0 "$spinup_pid" 2> /dev/null || break
  sleep 0.25
done
[ -n "$window" ] || { cat "$work/spinup.log" >&2; echo "render-spinup-frame: no simbody-visualizer window" >&2; exit 1; }
sleep 8.5  # the run's 6.8 s, and the last frames reach the window
kill -0 "$spinup_pid" 2> /dev/null ||
  { cat "$work/spinup.log" >&2; echo "render-spinup-frame: spinup ended before the capture" >&2; exit 1; }
DISPLAY=$display xwd -id "$window" -silent | xwdtopnm 2> /dev/null | pnmtopng > "$work/frame.png"
wait "$spinup_pid" || true
mv "$work/frame.png" "$out"
echo "wrote $out"
