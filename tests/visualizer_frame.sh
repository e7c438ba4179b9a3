#!/usr/bin/env bash
# simbody-visualizer starts on Debian and draws the deformed spin-up beam: one frame rendered
# on a virtual X server (scripts/render-spinup-frame.sh) must not be blank and must show the
# beam's orange axis. Skipped (exit 77) when Xvfb or the capture tools are missing.
# Usage: visualizer_frame.sh <build dir> <source dir>
set -u
build=$1 source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$source/scripts/render-spinup-frame.sh" "$build" "$work/frame.png"
status=$?
[ "$status" -eq 77 ] && { echo "visualizer_frame: skipped (no Xvfb or capture tools)"; exit 77; }
[ "$status" -eq 0 ] || { echo "FAIL: rendering the frame exited $status"; exit 1; }
histogram=$(pngtopnm "$work/frame.png" | ppmhist -noheader)
colours=$(echo "$histogram" | wc -l)
[ "$colours" -ge 4 ] || { echo "FAIL: the frame is blank ($colours colours)"; exit 1; }
# SimTK::Orange (1, 0.5, 0) in the 8-bit frame: red high, blue low, green between them.
orange=$(echo "$histogram" | awk '$1 > 200 && $3 < 50 && $2 > 80 && $2 < 180 { n += $5 } END { print n + 0 }')
[ "$orange" -ge 200 ] || { echo "FAIL: the beam is not in the frame ($orange orange pixels)"; exit 1; }
echo "visualizer_frame: $colours colours, $orange pixels of the beam"
