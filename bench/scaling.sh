#!/bin/sh
# scaling.sh: run time and peak memory per particle-step from 1e3 to 1e6 particles (the
# baseline's lattice enlarged at the same coverage and packing), single-threaded.
#   bench/scaling.sh [BUILD_DIR]   env: SIZES="28 50 90 160 290 520 912"
build=${1:-build}
bilayer=$(cd "$build" && pwd)/bilayer
src=$(cd "$(dirname "$0")/.." && pwd)
cd "$(mktemp -d)" || exit 1
for nx in ${SIZES:-28 50 90 160 290 520 912}; do
  n=$((nx * nx * 6 / 5))
  steps=$((100000000 / n)); [ "$steps" -gt 20000 ] && steps=20000; [ "$steps" -lt 400 ] && steps=400 # several list rebuilds (every ~90 steps)
  out=$(/usr/bin/time -f "%M" -o mem.txt "$bilayer" scenario "$src/bench/throughput.lua" nx="$nx" \
        settle=0.02 steps="$steps")
  ps=$(echo "$out" | sed 's/.*: \([0-9.e+]*\) particle-steps.*/\1/')
  np=$(echo "$out" | sed 's/.* \([0-9]*\) particles,.*/\1/')
  awk -v nx="$nx" -v n="$np" -v ps="$ps" -v kib="$(cat mem.txt)" -v steps="$steps" 'BEGIN {
    printf "SCALING nx %4d  %8d particles  %6d steps  %.3g particle-steps/s  %.1f ns/particle-step  peak %.0f MiB = %.0f B/particle\n",
      nx, n, steps, ps, 1e9 / ps, kib / 1024, kib * 1024 / n }'
done
