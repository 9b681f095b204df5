#!/bin/sh
# accuracy.sh: run time against error for dt = tn/20 ... tn/400, bilayer and LAMMPS side by
# side: binary-collision restitution (mean over 8 phases of the step) and duration, the energy
# drift of an elastic gas, the baseline's light-layer F and T_g against the smallest dt, and the
# wall time per simulated second. Writes accuracy.txt and accuracy.png in OUT (default docs/).
#   bench/accuracy.sh [BUILD_DIR]   env: DIVS="20 50 100 200 400" STAT_TIME=8 OUT=docs JOBS=2
# (JOBS: the statistics runs at a time; they are not timed, the cost columns come from
# separate runs one after the other)
build=${1:-build}
bilayer=$(cd "$build" && pwd)/bilayer
src=$(cd "$(dirname "$0")/.." && pwd)
out=$(cd "${OUT:-$src/docs}" && pwd)
DIVS=${DIVS:-"20 50 100 200 400"}
STAT_TIME=${STAT_TIME:-8}
work=$(mktemp -d)
cd "$work" || exit 1
cp "$src/bench/lammps/in.baseline" "$src/bench/lammps/in.binary" .
"$bilayer" scenario "$src/bench/lammps/write_state.lua" dir=. settle=0.3 > /dev/null
# the heavy-heavy law for LAMMPS's binary collision
cat > law.lua <<'LUA'
local sim = bilayer.baseline{nx = 4, ny = 4}
local l = sim:law("heavy", "heavy")
print(string.format("LAW %.17g %.17g %.17g", l.kn, l.gamma, l.kt))
LUA
law=$("$bilayer" scenario law.lua)
set -- $law; kn=$2 damp=$3 kt=$4
m=92.5e-6
: > table.txt
# the baseline statistics, JOBS runs at a time (both cores)
for div in $DIVS; do echo "$div"; done | xargs -P "${JOBS:-2}" -I{} sh -c \
  "'$bilayer' scenario '$src/bench/baseline_statistics.lua' div={} time=$STAT_TIME > stat_{}.txt"
for div in $DIVS; do
  dt=$(awk -v d="$div" 'BEGIN {printf "%.10g", 1e-3 / d}')
  set -- $("$bilayer" scenario "$src/bench/accuracy.lua" div="$div" | grep ACCURACY)
  eh=$3 el=$4 th=$5 worst=$6 drift=$7 wall=$8
  # LAMMPS: restitution over 8 phases, and its wall time per simulated second on the baseline
  le=0
  for k in 0 1 2 3 4 5 6 7; do
    gap=$(awk -v k="$k" -v dt="$dt" 'BEGIN {printf "%.10g", 2e-5 + k / 8 * 0.5 * dt}')
    e=$(lmp -in in.binary -var kn "$kn" -var damp "$damp" -var kt "$kt" -var m1 $m -var m2 $m \
          -var dt "$dt" -var gap "$gap" -log none | awk '/^RESTITUTION/ {print $2}')
    le=$(awk -v a="$le" -v e="$e" 'BEGIN {d = e - 0.5; if (d < 0) d = -d; print a + d / 0.5 / 8}')
  done
  steps=$(awk -v d="$div" 'BEGIN {printf "%d", 0.1 / (1e-3 / d)}')
  lmp -in in.baseline -var steps "$steps" -var measure 0 -var glued 0 -var dt "$dt" -log none \
      -screen lammps.out > /dev/null
  lwall=$(awk '/Loop time/ {print $4 / 0.1}' lammps.out)
  set -- $(grep STATISTICS "stat_$div.txt")
  echo "$div $eh $el $th $worst $drift $wall $le $lwall $3 $4 $5 $6 $7 $8" >> table.txt
done
# the table, F and T_g against the smallest dt
ref=$(tail -1 table.txt)
{
  echo "| dt | e_n error hh (0.5) | e_n error hl (0.7) | t_n error | gas energy: max / drift | wall s per sim. s | LAMMPS e_n error hh | LAMMPS wall s per sim. s | light F | light T_g (J) | heavy F |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  awk -v ref="$ref" 'BEGIN {split(ref, r)} {
    dF = $10 - r[10]; sF = sqrt($11^2 + r[11]^2); dT = ($12 - r[12]) / r[12]; sT = sqrt($13^2 + r[13]^2) / r[12]
    printf "| tn/%d | %.2e | %.2e | %.2e | %.1e / %.1e | %.1f | %.2e | %.1f | %.3f +- %.3f (%+.1f sigma) | %.4g +- %.2g (%+.1f sigma) | %.2f +- %.2f |\n",
      $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, (sF > 0 ? dF / sF : 0), $12, $13, (sT > 0 ? dT / sT : 0), $14, $15 }' table.txt
} > "$out/accuracy.txt"
cat "$out/accuracy.txt"
gnuplot <<GP
set terminal pngcairo size 900,650 noenhanced
set output '$out/accuracy.png'
set logscale xy
set grid
set xlabel 'wall seconds per simulated second of the baseline (3004 particles, one core)'
set ylabel 'relative error of the binary-collision restitution (e_n = 0.5)'
set key bottom left
set title 'error against cost: bilayer and LAMMPS, dt = tn/20 ... tn/400'
plot '$work/table.txt' u 7:2:(sprintf("tn/%d", \$1)) w lp pt 7 lw 2 t 'bilayer (second-order dashpot, edge correction)', \
     '' u 7:2:(sprintf("tn/%d", \$1)) w labels offset 0,1 notitle, \
     '' u 9:8 w lp pt 5 lw 2 t 'LAMMPS pair granular (half-step dashpot)', \
     '' u 9:8:(sprintf("tn/%d", \$1)) w labels offset 0,-1 notitle, \
     1e-3 w l dt 2 t '1e-3'
GP
cp table.txt "$out/accuracy_raw.txt"
rm -rf "$work"
