#!/usr/bin/env bash
# Regenerates the figures in docs/ from the examples (run on demand; a few minutes): spin-up
# tip deflection for 1 beam, 4 beams in series and the linear FFR model; Princeton flap, lag and
# twist against the root angle with the ANSYS reference points; the Campbell diagram; the rotor
# example's spin-up and its Campbell diagram.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-dependencies.sh
command -v gnuplot > /dev/null || { export DEBIAN_FRONTEND=noninteractive; apt-get update; apt-get install -y gnuplot-nox; }
scripts/build.sh
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
bin=build/examples
"$bin/spinup/spinup" --out "$out/spinup1.csv" | tail -1
"$bin/spinup/spinup" --beams 4 --out "$out/spinup4.csv" | tail -1
# The linear model diverges (exit status 1, by design): its CSV up to the divergence is plotted.
"$bin/spinup/spinup" --linear --out "$out/spinuplinear.csv" | tail -1 || true
"$bin/princeton/princeton" --out "$out/princeton.csv" > /dev/null
"$bin/campbell/campbell" --out "$out/campbell.csv" > /dev/null
# The rotor: a finer Campbell sweep than the example prints (its --campbell-out at 5 speeds).
"$bin/rotor/rotor" --out "$out/rotor.csv" --campbell-out "$out/rotor-campbell.csv" > /dev/null
for curve in flap:1 lag:1 flap:2 torsion:1; do
    awk -F, -v family="${curve%%:*}" -v mode="${curve##*:}" 'NR == 1 || ($2 == family && $3 == mode)' \
        "$out/rotor-campbell.csv" > "$out/rotor-${curve%%:*}${curve##*:}.csv"
done
# One file per family and mode number (with the header line: gnuplot reads column heads), so
# that gnuplot joins each curve's points.
for curve in flap:1 lag:1 flap:2 lag:2 torsion:1; do
    awk -F, -v family="${curve%%:*}" -v mode="${curve##*:}" 'NR == 1 || ($3 == mode && $4 == family)' \
        "$out/campbell.csv" > "$out/campbell-${curve%%:*}${curve##*:}.csv"
done

gnuplot <<GNUPLOT
set datafile separator ','
set terminal pngcairo size 900,560 font ',11'
set key autotitle columnhead

set output 'docs/spinup.png'
set title 'Planar spin-up (E = 6.8952e10 Pa, Omega = 4 rad/s, T = 15 s)'
set xlabel 't [s]'; set ylabel 'tip deflection in the root frame [m]'
set yrange [-1.5:1.5]
plot '$out/spinup1.csv' using 1:2 with lines lw 2 title '1 beam x 2 modes', \
     '$out/spinup4.csv' using 1:2 with lines lw 2 dt 2 title '4 beams in series', \
     '$out/spinuplinear.csv' using 1:2 with lines lw 2 title 'linear FFR (diverges)'

set output 'docs/princeton.png'
set terminal pngcairo size 1200,560 font ',10'
unset title
set multiplot layout 1,3 title 'Princeton beam: tip response vs root angle (1 and 5 beams in series; black: ANSYS, Obrezkov et al. 2022)'
set xlabel 'theta [deg]'; unset yrange
set key left top font ',8'
set xrange [0:90]
set ylabel 'flap [m]'
plot for [P in '4.448 8.896 13.345'] for [N in '1 5'] '$out/princeton.csv' \
       using (\$1==P+0 && \$3==N+0 ? \$2 : 1/0):(abs(\$4)) with linespoints title sprintf('%s N, %s beam(s)', P, N), \
     '-' using 1:2 with points pt 7 ps 1.5 lc 'black' title 'ANSYS (Obrezkov 2022)'
45,0.10899
90,0.14625
45,0.15647
90,0.20068
e
set ylabel 'lag [m]'
plot for [P in '4.448 8.896 13.345'] for [N in '1 5'] '$out/princeton.csv' \
       using (\$1==P+0 && \$3==N+0 ? \$2 : 1/0):(abs(\$5)) with linespoints notitle, \
     '-' using 1:2 with points pt 7 ps 1.5 lc 'black' notitle
45,0.008837
45,0.015186
e
set ylabel 'twist [deg]'
plot for [P in '4.448 8.896 13.345'] for [N in '1 5'] '$out/princeton.csv' \
       using (\$1==P+0 && \$3==N+0 ? \$2 : 1/0):7 with linespoints notitle
unset multiplot

set output 'docs/campbell.png'
set terminal pngcairo size 900,560 font ',11'
set key left top
unset xrange
set title 'Rotating cantilever: Campbell diagram (library linearization, 1 spatial beam)'
set xlabel 'delta = Omega / sqrt(EI / rho A L^4)'; set ylabel 'lambda = omega / sqrt(EI / rho A L^4)'
plot '$out/campbell-flap1.csv' using 2:6 with linespoints title 'flap 1', \
     '$out/campbell-lag1.csv' using 2:6 with linespoints title 'lag 1', \
     '$out/campbell-flap2.csv' using 2:6 with linespoints title 'flap 2', \
     '$out/campbell-lag2.csv' using 2:6 with linespoints title 'lag 2', \
     '$out/campbell-torsion1.csv' using 2:6 with linespoints title 'torsion 1', \
     x with lines dt 3 lc 'gray' title '1 per rev'

set output 'docs/rotor.png'
set terminal pngcairo size 900,900 font ',11'
set multiplot layout 2,1
set key right top
set title 'Rotor: 5 m pretwisted tapered blade (examples/rotor/blade.csv), precone 2.5 deg, spun up to 6 rad/s in 4 s'
set xlabel 't [s]'; set ylabel 'tip in the root frame [m]'
unset yrange
set y2label 'root flap moment [kN m]'; set y2tics; set ytics nomirror
plot '$out/rotor.csv' using 1:4 with lines title 'flap', \
     '' using 1:5 with lines title 'lag', \
     '' using 1:(\$8 / 1000) axes x1y2 with lines dt 2 title 'root flap moment'
unset y2label; unset y2tics; set ytics mirror
set key left top
set title 'Rotor Campbell diagram (library linearization about the steady coned state)'
set xlabel 'Omega [rad/s]'; set ylabel 'frequency [rad/s]'
set yrange [0:80]
plot '$out/rotor-flap1.csv' using 1:4 with linespoints title 'flap 1', \
     '$out/rotor-lag1.csv' using 1:4 with linespoints title 'lag 1', \
     '$out/rotor-flap2.csv' using 1:4 with linespoints title 'flap 2', \
     x with lines dt 3 lc 'gray' title '1 per rev', \
     2 * x with lines dt 3 lc 'gray' notitle, 3 * x with lines dt 3 lc 'gray' notitle
unset multiplot
GNUPLOT
echo "wrote docs/spinup.png docs/princeton.png docs/campbell.png docs/rotor.png"
