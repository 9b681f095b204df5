#!/bin/sh
# omp_two.sh: two OpenMP threads against one on this machine, measured as bench/compare.sh
# measures bilayer: ROUNDS alternated runs, the median of the ratios and how many fell below 1.5.
# bench/omp_two.c has bilayer's step shape (per-particle updates, BARRIERS barriers a step, a
# read of the other thread's particles); N and STEPS default to a step as long as bilayer's
# baseline (about 90 us). The same script then times bilayer's baseline the same way, if a
# build folder is given, so that both answers come from one sitting.
#   bench/omp_two.sh [BUILD_DIR]   env: ROUNDS=9 N=45000 STEPS=5000 BARRIERS=3 BSTEPS=20000
#     BARGS="" (more throughput.lua arguments, e.g. glued=true)
set -e
src=$(cd "$(dirname "$0")/.." && pwd)
ROUNDS=${ROUNDS:-9} N=${N:-45000} STEPS=${STEPS:-5000} BARRIERS=${BARRIERS:-3}
BSTEPS=${BSTEPS:-20000} BARGS=${BARGS:-}
bilayer=""
[ -n "$1" ] && bilayer=$(cd "$1" && pwd)/bilayer
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cc -O2 -fopenmp -o "$work/omp_two" "$src/bench/omp_two.c"
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
rate() { sed 's/.* \([0-9.e+]*\) element-steps.*/\1/'; }
brate() { sed 's/.*: \([0-9.e+]*\) particle-steps.*/\1/'; }

report() { # label, file of "one two" rates per round
  awk '{print $2 / $1}' "$2" > "$work/r.txt"
  low=$(awk '$1 < 1.5' "$work/r.txt" | wc -l)
  printf "%s: two threads / one, median %.2f (min %.2f, max %.2f); %d of %d rounds below 1.5\n" \
    "$1" "$(median < "$work/r.txt")" "$(sort -g "$work/r.txt" | head -1)" \
    "$(sort -g "$work/r.txt" | tail -1)" "$low" "$ROUNDS"
}

: > "$work/omp.txt"
for r in $(seq "$ROUNDS"); do
  one=$("$work/omp_two" 1 "$N" "$STEPS" "$BARRIERS" | rate)
  two=$("$work/omp_two" 2 "$N" "$STEPS" "$BARRIERS" | rate)
  echo "$one $two" >> "$work/omp.txt"
  echo "  round $r, omp_two N=$N, $BARRIERS barriers/step: one thread $one, two $two element-steps/s"
done
report "omp_two (N = $N, $BARRIERS barriers a step)" "$work/omp.txt"

if [ -n "$bilayer" ]; then
  : > "$work/b.txt"
  for r in $(seq "$ROUNDS"); do
    one=$("$bilayer" scenario "$src/bench/throughput.lua" steps="$BSTEPS" threads=1 $BARGS | brate)
    two=$("$bilayer" scenario "$src/bench/throughput.lua" steps="$BSTEPS" threads=2 $BARGS | brate)
    echo "$one $two" >> "$work/b.txt"
    echo "  round $r, bilayer baseline: one thread $one, two $two particle-steps/s"
  done
  report "bilayer throughput.lua $BARGS" "$work/b.txt"
fi
