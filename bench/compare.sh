#!/bin/sh
# compare.sh: bilayer against LAMMPS on the baseline, side by side, from the same settled state:
# particle-steps per second (median of ROUNDS alternated runs each, and the median ratio) and
# peak memory, single-threaded and on two cores (2 threads / 2 MPI ranks). With AGREE=1 it also
# runs both for the same simulated time and compares the light layer's F and T_g.
#   bench/compare.sh [BUILD_DIR]   env: STEPS=100000 ROUNDS=3 C=0.2 GLUED=0 MU=0.5 AGREE=0 TIME=4
set -e
build=${1:-build}
bilayer=$(cd "$build" && pwd)/bilayer
src=$(cd "$(dirname "$0")/.." && pwd)
STEPS=${STEPS:-100000} ROUNDS=${ROUNDS:-3} C=${C:-0.2} GLUED=${GLUED:-0} MU=${MU:-0.5}
work=$(mktemp -d)
cd "$work"
cp "$src/bench/lammps/in.baseline" .
glued=false; [ "$GLUED" = 1 ] && glued=true
"$bilayer" scenario "$src/bench/lammps/write_state.lua" c="$C" mu="$MU" dir=. > /dev/null

median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

run_bilayer() { # threads -> particle-steps/s and peak KiB on stdout
  /usr/bin/time -f "%M" -o mem.txt "$bilayer" scenario "$src/bench/throughput.lua" c="$C" mu="$MU" \
    glued="$glued" steps="$STEPS" threads="$1" | sed 's/.*: \([0-9.e+]*\) particle-steps.*/\1/'
  cat mem.txt
}
run_lammps() { # ranks
  if [ "$1" = 1 ]; then launcher=""; else launcher="mpirun --allow-run-as-root --oversubscribe -np $1"; fi
  /usr/bin/time -f "%M" -o mem.txt $launcher lmp -in in.baseline -var steps "$STEPS" -var measure 0 \
    -var glued "$GLUED" -log none -screen lammps.out > /dev/null
  n=$(grep -m1 "atoms in group all\|atoms$" lammps.out >/dev/null; awk '/Loop time/ {print $9 * $(NF-1) / $4}' lammps.out)
  echo "$n"
  cat mem.txt
}

for mode in 1 2; do
  : > b.txt; : > l.txt; : > r.txt
  for r in $(seq "$ROUNDS"); do
    set -- $(run_bilayer "$mode"); b=$1 bm=$2
    set -- $(run_lammps "$mode"); l=$1 lm=$2
    echo "$b" >> b.txt; echo "$l" >> l.txt
    echo "$b $l" | awk '{print $1 / $2}' >> r.txt
    echo "  round $r, $mode core(s): bilayer $b, LAMMPS $l particle-steps/s; peak memory $bm KiB, $lm KiB (per process)"
  done
  printf "%s core(s), c = %s%s, %s steps: bilayer %.3g, LAMMPS %.3g particle-steps/s (medians of %s); median ratio %.2f\n" \
    "$mode" "$C" "$([ "$GLUED" = 1 ] && echo ', heavy glued')" "$STEPS" "$(median < b.txt)" "$(median < l.txt)" \
    "$ROUNDS" "$(median < r.txt)"
done

if [ "${AGREE:-0}" = 1 ]; then
  TIME=${TIME:-4}
  steps=$(awk -v t="$TIME" 'BEGIN {printf "%d", t / 1e-5}')
  lmp -in in.baseline -var steps "$steps" -var measure 1 -var glued "$GLUED" -log none -screen none
  # Both start from the same settled state but not the same trajectory (LAMMPS's springs start
  # from zero and its plate phase is a quarter period off), so they agree when their averages
  # over TIME seconds differ by less than 3 combined block-averaged standard errors.
  { "$bilayer" scenario "$src/bench/lammps/moments.lua" file=moments.txt
    "$bilayer" scenario "$src/bench/agree.lua" c="$C" mu="$MU" time="$TIME" glued="$glued"; } |
    tee agree.txt | grep -v AGREE
  grep AGREE agree.txt | awk '{F[$2]=$3; sF[$2]=$4; T[$2]=$5; sT[$2]=$6} END {
    zF = (F["bilayer"] - F["lammps"]) / sqrt(sF["bilayer"]^2 + sF["lammps"]^2)
    zT = (T["bilayer"] - T["lammps"]) / sqrt(sT["bilayer"]^2 + sT["lammps"]^2)
    ok = (zF < 3 && zF > -3 && zT < 3 && zT > -3)
    printf "agreement after the same simulated time: F differs by %+.2f sigma, T_g by %+.2f sigma (%.2f %%): %s\n",
      zF, zT, 100 * (T["bilayer"] - T["lammps"]) / T["lammps"], ok ? "agree (within 3 sigma)" : "DISAGREE" }' 
fi
rm -rf "$work"
