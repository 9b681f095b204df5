#!/bin/sh
# skip.sh: what a scene does not need costs nothing. Times per step (median of ROUNDS) of the
# baseline, the glued heavy layer, friction off (mu = 0), with observers attached, and the
# rebuild rate and cost against the skin.
#   bench/skip.sh [BUILD_DIR]   env: STEPS=30000 ROUNDS=3
build=${1:-build}
bilayer=$(cd "$build" && pwd)/bilayer
src=$(cd "$(dirname "$0")/.." && pwd)
STEPS=${STEPS:-30000} ROUNDS=${ROUNDS:-3}
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
measure() { # label, throughput.lua arguments -> median microseconds per step
  label=$1; shift
  for r in $(seq "$ROUNDS"); do
    "$bilayer" scenario "$src/bench/throughput.lua" steps="$STEPS" "$@" |
      sed 's/.* in \([0-9.]*\) s:.*list pairs per particle, \([0-9]*\) rebuilds.*/\1 \2/'
  done > m.txt
  us=$(awk -v s="$STEPS" '{print $1 / s * 1e6}' m.txt | median)
  rb=$(awk '{print $2}' m.txt | median)
  printf "%-44s %8.1f us/step  %6s rebuilds in %s steps\n" "$label" "$us" "$rb" "$STEPS"
}
cd "$(mktemp -d)" || exit 1
measure "baseline (c = 0.2, mu = 0.5)"
measure "heavy layer glued" glued=true
measure "friction off (mu = 0)" mu=0
measure "baseline + velocity observers (2)" observers=velocity
measure "baseline + collisions observer (events)" observers=collisions
for skin in 0.1e-3 0.25e-3 0.5e-3 0.75e-3 1e-3 1.5e-3; do
  measure "skin $skin m" skin="$skin"
done
