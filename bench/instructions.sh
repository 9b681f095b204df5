#!/bin/sh
# instructions.sh: instructions per particle-step of the step loop, counted by valgrind
# (callgrind), which a busy machine does not disturb: the settled baseline (bench/state_io.lua)
# run for S1 and for S2 steps, and the difference of the two counts divided by (S2 - S1) n,
# so that loading the state and the first force evaluation cancel. valgrind 3.19 lacks
# AVX-512: give a build made with -DBILAYER_ARCH=x86-64-v3 (AVX2).
#   bench/instructions.sh BUILD_DIR [state_io.lua arguments]   env: S1=200 S2=1200
set -e
bilayer=$(cd "$1" && pwd)/bilayer
shift
extra="$*" # (words without spaces)
src=$(cd "$(dirname "$0")/.." && pwd)
S1=${S1:-200} S2=${S2:-1200}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$bilayer" scenario "$src/bench/state_io.lua" mode=save file=state.lua $extra > /dev/null
count() { # steps -> instructions of the whole run
  valgrind --tool=callgrind --callgrind-out-file=cg.out "$bilayer" scenario \
    "$src/bench/state_io.lua" mode=run file=state.lua steps="$1" $extra > run.txt 2> /dev/null
  awk '/^(summary|totals):/ {print $2; exit}' cg.out
}
i1=$(count "$S1") i2=$(count "$S2")
n=$(sed 's/^\([0-9]*\) particles.*/\1/' run.txt)
awk -v a="$i1" -v b="$i2" -v s1="$S1" -v s2="$S2" -v n="$n" 'BEGIN {
  printf "%d particles: %.1f instructions per particle-step (%d - %d steps)\n", n, (b - a) / ((s2 - s1) * n), s2, s1 }'
