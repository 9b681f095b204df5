#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# bench/verification.sh: the figures of docs/verification.md. Runs Chung & Ooi's eight tests
# (tests/physics/chung_ooi_*_test.lua) with write=DIR and plots each curve beside its reference
# with gnuplot into docs/verification/. Usage: bench/verification.sh [BUILD_DIR] (default build).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
data=$(mktemp -d)
trap 'rm -rf "$data"' EXIT
out=$root/docs/verification
mkdir -p "$out"
"$build/bilayer" test "$root"/tests/physics/chung_ooi_*_test.lua write="$data"
term='set terminal pngcairo size 1100,450 font ",10"; set grid; set key top right'

# tests 1 and 2: the force against time, both laws, beside the reference (lines)
for t in 1 2; do
  case $t in 1) mats="glass limestone";; 2) mats="al_alloy mg_alloy";; esac
  {
    echo "$term; set output '$out/co$t.png'; set multiplot layout 1,2"
    for m in $mats; do
      echo "set title 'test $t, $m'; set xlabel 't (us)'; set ylabel 'F (kN)'"
      echo "plot '$data/co${t}_${m}_hertz_ref.dat' u (\$1*1e6):(\$2/1e3) w l lw 2 t 'Hertz (reference)', \
        '$data/co${t}_${m}_hertz.dat' every 4 u (\$1*1e6):(\$2/1e3) w p pt 6 t 'hertz law, dt = t_c/100', \
        '$data/co${t}_${m}_linear_ref.dat' u (\$1*1e6):(\$2/1e3) w l lw 2 dt 2 t 'oscillator (reference)', \
        '$data/co${t}_${m}_linear.dat' every 4 u (\$1*1e6):(\$2/1e3) w p pt 4 t 'linear law, dt = t_c/100'"
    done
    echo "unset multiplot"
  } | gnuplot
done

# test 3: restitution obtained against asked
{
  echo "$term; set output '$out/co3.png'; set multiplot layout 1,2; set key top left"
  for m in al_oxide cast_iron; do
    echo "set title 'test 3, $m'; set xlabel 'e asked'; set ylabel 'rebound restitution'"
    echo "plot x w l lt 0 t 'e asked', \
      '$data/co3_${m}_hertz.dat' u 1:3 w l lw 2 t 'hertz law (reference: Tsuji damping)', \
      '$data/co3_${m}_hertz.dat' u 1:2 w p pt 6 ps 1.5 t 'hertz law, bilayer', \
      '$data/co3_${m}_linear.dat' u 1:3 w l lw 2 dt 2 t 'linear law (reference)', \
      '$data/co3_${m}_linear.dat' u 1:2 w p pt 4 ps 1.5 t 'linear law, bilayer'"
  done
  echo "unset multiplot"
} | gnuplot

# tests 4 to 8: each quantity against the sweep's variable: bilayer (points, t_c/100), the law's
# solution (lines), Walton's rigid-body curve (dashed, from the hertz run's normal restitution)
oblique() { # test cases... ; quantities from the data file's header
  t=$1; shift
  f=$data/co${t}_$1_hertz.dat
  nq=$(head -1 "$f" | awk -F';' '{print NF - 1}')
  {
    echo "set terminal pngcairo size $((450 * nq)),$((380 * $#)) font ',9'; set grid; set key top right font ',8'"
    echo "set output '$out/co$t.png'; set multiplot layout $#,$nq"
    for c in "$@"; do
      for q in $(seq 1 "$nq"); do
        name=$(head -1 "$f" | awk -F';' -v q=$((q + 1)) '{split($q, a, ":"); print a[1]}' | sed 's/^ //; s/_/ /g')
        x=$(head -1 "$f" | awk -F';' '{sub(/^# /, "", $1); print $1}' | sed 's/_/ /g')
        s=$((4 * q - 2)); r=$((s + 1)); w=$((s + 3))
        echo "set title \"test $t, $(echo "$c" | sed 's/_/ /g'): $name\"; set xlabel \"$x\"; set ylabel ''"
        echo "plot '$data/co${t}_${c}_hertz.dat' u 1:$w w l lt 0 lw 2 t 'Walton (rigid body)', \
          '$data/co${t}_${c}_hertz.dat' u 1:$r w l lw 2 lc 1 t 'hertz law (reference)', \
          '$data/co${t}_${c}_hertz.dat' u 1:$s w p pt 6 lc 1 t 'hertz, bilayer', \
          '$data/co${t}_${c}_linear.dat' u 1:$r w l lw 2 lc 2 dt 2 t 'linear law (reference)', \
          '$data/co${t}_${c}_linear.dat' u 1:$s w p pt 4 lc 2 t 'linear, bilayer'"
      done
    done
    echo "unset multiplot"
  } | gnuplot
}
oblique 4 al_oxide al_alloy
oblique 5 al_oxide
oblique 6 al_alloy nylon
oblique 7 al_alloy copper
oblique 8 al_mg
echo "figures in $out"
