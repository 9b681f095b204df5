#!/bin/sh
# hertz_lammps.sh: the Hertz-Mindlin law (sim:contact{model = "hertz"}) against LAMMPS's
# pair_style granular hertz/material + damping tsuji + tangential mindlin on head-on binary
# collisions: restitution for e = 0.5, 0.7, 0.9 at 0.1, 0.5 and 2 m/s, equal and unequal masses,
# dt = 1e-6 s (about t_c/100). Fails when a restitution differs by more than TOL (relative).
#   bench/hertz_lammps.sh [BUILD_DIR]   env: TOL=2e-3 E=1e8 NU=0.3
set -e
build=${1:-build}
bilayer=$(cd "$build" && pwd)/bilayer
src=$(cd "$(dirname "$0")/.." && pwd)
TOL=${TOL:-2e-3} E=${E:-1e8} NU=${NU:-0.3}
command -v lmp > /dev/null || { echo "hertz_lammps.sh: no lmp (apt-get install lammps)"; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
echo "    m2       e     v     LAMMPS       bilayer      law          relative difference"
worst=0
for m2 in 92.5e-6 22.9e-6; do
  for e in 0.5 0.7 0.9; do
    for v in 0.1 0.5 2; do
      l=$(lmp -in "$src/bench/lammps/in.hertz" -var E "$E" -var e "$e" -var nu "$NU" -var m1 92.5e-6 \
            -var m2 "$m2" -var v "$v" -var dt 1e-6 -var gap 1e-6 -log none | awk '/^RESTITUTION/ {print $2}')
      set -- $("$bilayer" scenario "$src/bench/hertz.lua" E="$E" nu="$NU" e="$e" m2="$m2" v="$v" | \
               awk '/^RESTITUTION/ {print $2, $4}')
      d=$(echo "$l $1" | awk '{d = ($2 - $1) / $1; print (d < 0) ? -d : d}')
      worst=$(echo "$worst $d" | awk '{print ($2 > $1) ? $2 : $1}')
      printf "%10s %5s %5s  %.7f    %.7f    %.7f    %.2e\n" "$m2" "$e" "$v" "$l" "$1" "$2" "$d"
    done
  done
done
echo "largest relative difference $worst (tolerance $TOL)"
echo "$worst $TOL" | awk '{exit !($1 <= $2)}'
