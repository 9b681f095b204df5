#!/bin/sh
# scaling.sh: run time and peak memory per particle-step from 1e3 to 1e6 particles, single-threaded.
#   bench/scaling.sh [BUILD_DIR]   env: TILES="1 2 3 6 10 19 33"  (MODE=lattice SIZES="28 50 90 160 290 520 912")
#     ARGS="" (more arguments for the script, e.g. sort_every=0)
# By default every size is the same settled state: a 942-particle baseline (28 x 28 heavy) settled
# for 1 s, copied k x k times (bench/scaling_tiled.lua), so that the cost per particle-step compares
# like with like. MODE=lattice times the baseline's lattice enlarged at the same coverage, 0.02 s
# after it was built: the layers are then still falling, with fewer contacts the more steps a size
# is timed over (the table before 2026-12-20).
build=${1:-build}
bilayer=$(cd "$build" && pwd)/bilayer
src=$(cd "$(dirname "$0")/.." && pwd)
cd "$(mktemp -d)" || exit 1
mode=${MODE:-tiles}
case $mode in
  lattice) list=${SIZES:-28 50 90 160 290 520 912} ;;
  tiles) list=${TILES:-1 2 3 6 10 19 33} ;;
  *) echo "scaling.sh: MODE must be tiles or lattice (got '$mode')" >&2; exit 2 ;;
esac
for s in $list; do
  if [ "$mode" = lattice ]; then
    n=$((s * s * 6 / 5)) script=throughput.lua arg="nx=$s settle=0.02 $ARGS"
  else
    n=$((s * s * 942)) script=scaling_tiled.lua arg="k=$s $ARGS"
  fi
  steps=$((100000000 / n)); [ "$steps" -gt 20000 ] && steps=20000; [ "$steps" -lt 400 ] && steps=400 # several list rebuilds (every ~90 steps)
  set -- "$src/bench/$script" $arg steps="$steps"
  out=$(/usr/bin/time -f "%M" -o mem.txt "$bilayer" scenario "$@")
  ps=$(echo "$out" | sed 's/.*: \([0-9.e+]*\) particle-steps.*/\1/')
  np=$(echo "$out" | sed 's/.* \([0-9]*\) particles,.*/\1/')
  awk -v s="$s" -v n="$np" -v ps="$ps" -v kib="$(cat mem.txt)" -v steps="$steps" 'BEGIN {
    printf "SCALING %4d  %8d particles  %6d steps  %.3g particle-steps/s  %.1f ns/particle-step  peak %.0f MiB = %.0f B/particle\n",
      s, n, steps, ps, 1e9 / ps, kib / 1024, kib * 1024 / n }'
done
