#!/bin/sh
# run.sh SRC_DIR BUILD_DIR: the rings hold in the tree and the build (check.sh), and the check
# fails on a tree with a misplaced include, an inward ring reaching outward, and a hand-written
# prototype.
src=$1 build=$2 here=$(cd "$(dirname "$0")" && pwd)
"$here/check.sh" "$src" "$build" || exit 1
tmp=$(mktemp -d)
cp -r "$src" "$tmp/src"
sed -i '1i #include <hdf5.h>' "$tmp/src/engine/sim.c"
sed -i '1i #include "lua_util.h"' "$tmp/src/observers/registry.c"
printf 'int bl_made_up(int x);\n' >> "$tmp/src/io/h5md.c"
sed -i '1i #include <microhttpd.h>' "$tmp/src/io/state_io.c"
sed -i '1i #include "bilayer_io.h"' "$tmp/src/view/view.c"
out=$("$here/check.sh" "$tmp/src") && { echo "FAIL: the check passed a broken tree"; exit 1; }
echo "$out"
for want in "engine/sim.c includes hdf5.h outside src/io/" \
            "observers/registry.c (ring observers) includes lua_util.h of an outer ring" \
            "io/h5md.c: a prototype of bl_made_up written by hand" \
            "io/state_io.c includes microhttpd.h outside src/view/" \
            "view/view.c (ring view) includes bilayer_io.h of an outer ring"; do
  echo "$out" | grep -qF "$want" || { echo "FAIL: the check missed: $want"; exit 1; }
done
rm -rf "$tmp"
echo "ok: the check fails on misplaced includes (HDF5, microhttpd), outward includes (observers, view) and a hand-written prototype"
