#!/bin/sh
# make.sh BILAYER: the runs behind docs/figures/ (about 15 minutes on one idle core) and their
# figures, written into the current folder: figures.h5 (every observer), mixing.h5 (a Gamma
# ramp), sweep_c0.2.h5 and sweep_c0.4.h5 (a coverage sweep), then `bilayer plot` on each.
set -e
bilayer=$1 here=$(cd "$(dirname "$0")" && pwd)
"$bilayer" scenario "$here/figures.lua"
"$bilayer" scenario mixing.lua time=3 settle=0.5 output=mixing.h5 overwrite=true
for c in 0.2 0.4; do
  "$bilayer" scenario baseline.lua coverage=$c time=1.5 transient=0.5 output=sweep_c$c.h5 \
    overwrite=true
done
"$bilayer" plot figures.h5
"$bilayer" plot mixing.h5
"$bilayer" plot sweep_c0.2.h5 sweep_c0.4.h5 sweep
