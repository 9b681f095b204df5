#!/bin/sh
# run.sh BILAYER DIR: bilayer export keeps the particles' ids and the species' order of the
# script (order.lua makes "zinc" before "argon"), and writes the columns OVITO's LAMMPS dump
# reader maps: ITEM: TIME, element, omega*, radius, mass, and z bounds that hold the particles.
bilayer=$1 here=$2 fails=0
cd "$(mktemp -d)" || exit 1
"$bilayer" scenario "$here/order.lua" > /dev/null || { echo "FAIL  order.lua did not run"; exit 1; }
"$bilayer" export order.h5 > /dev/null || { echo "FAIL  export"; exit 1; }
check() { if [ "$1" = 0 ]; then echo "ok    $2"; else echo "FAIL  $2"; fails=$((fails + 1)); fi; }
awk '/^ITEM: ATOMS/ {n++; next} /^ITEM:/ {a = 0} n == 1 && !/^ITEM/ && NF > 2' order.dump > first.txt
diff expected.txt first.txt > diff.txt
check $? "first frame: ids, types, elements and every column as the script set them$(sed 's/^/\n      /' diff.txt)"
[ "$(sed -n 1p order.dump)" = "ITEM: TIME" ] && [ "$(sed -n 2p order.dump)" = 0 ]
check $? "ITEM: TIME first, 0 s at step 0"
grep -qx "ITEM: ATOMS id type element x y z vx vy vz omegax omegay omegaz radius mass" order.dump
check $? "the columns: id type element x y z vx vy vz omegax omegay omegaz radius mass"
# z bounds: the lowest particle's bottom (z 0.007 - 1.5 mm) to the highest's top (0.019 + 1 mm),
# the particles fall during the 20 steps, so the bounds hold every frame
bounds=$(awk '/^ITEM: BOX BOUNDS/ {getline; getline; getline; print; exit}' order.dump)
echo "$bounds" | awk '{exit !($1 <= 0.0055 && $1 > 0.005 && $2 >= 0.0199 && $2 < 0.0201)}'
check $? "z bounds from the data: $bounds"
times=$(grep -c "^ITEM: TIME$" order.dump)
[ "$times" = 3 ]; check $? "3 frames (steps 0, 10, 20): $times"
echo "$fails failed"
[ "$fails" = 0 ]
