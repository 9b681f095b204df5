#!/bin/sh
# ab.sh: two builds of bilayer on the same throughput run, alternated ROUNDS times in one
# script: the median particle-steps/s of each and the median of the per-round ratios B / A, a
# figure that a busy machine disturbs much less than either rate.
#   bench/ab.sh BUILD_A BUILD_B [script arguments]   env: ROUNDS=5 SCRIPT=throughput.lua
#   e.g. bench/ab.sh /tmp/main-build build steps=20000 threads=2
#        SCRIPT=scaling_tiled.lua bench/ab.sh /tmp/main-build build k=19 steps=400 (3.4e5 particles)
set -e
a=$(cd "$1" && pwd)/bilayer b=$(cd "$2" && pwd)/bilayer
shift 2
src=$(cd "$(dirname "$0")/.." && pwd)
ROUNDS=${ROUNDS:-5} SCRIPT=${SCRIPT:-throughput.lua}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
rate() { bin=$1; shift; "$bin" scenario "$src/bench/$SCRIPT" "$@" | sed 's/.*: \([0-9.e+]*\) particle-steps.*/\1/'; }
for r in $(seq "$ROUNDS"); do
  ra=$(rate "$a" "$@") rb=$(rate "$b" "$@")
  echo "$ra $rb" >> "$work/ab.txt"
  echo "  round $r: A $ra, B $rb particle-steps/s"
done
printf "A %.3g, B %.3g particle-steps/s (medians of %s); B / A: median %.3f (min %.3f, max %.3f)\n" \
  "$(cut -d' ' -f1 "$work/ab.txt" | median)" "$(cut -d' ' -f2 "$work/ab.txt" | median)" "$ROUNDS" \
  "$(awk '{print $2 / $1}' "$work/ab.txt" | median)" "$(awk '{print $2 / $1}' "$work/ab.txt" | sort -g | head -1)" \
  "$(awk '{print $2 / $1}' "$work/ab.txt" | sort -g | tail -1)"
