#!/bin/sh
# run.sh BILAYER: a short run's output opened in ParaView's pvpython (check.py): points, times in
# seconds and every array against the HDF5 file, with the default and the legacy XDMF reader.
# Fails where ParaView is not installed: the README's test command installs it, so a missing
# pvpython is a missing install, which a skip would hide behind a green run.
bilayer=$1 here=$(cd "$(dirname "$0")" && pwd)
command -v pvpython > /dev/null || { echo "FAIL  pvpython not found (apt-get install paraview)"; exit 1; }
cd "$(mktemp -d)" || exit 1
cat > short.lua <<'LUA'
local sim = bilayer.baseline{nx = 8, ny = 8}
sim:output{file = "short.h5", interval = 1e-4, overwrite = true}
sim:run{steps = 30}
LUA
"$bilayer" scenario short.lua || { echo "FAIL  short.lua did not run"; exit 1; }
# pvpython's messages about its display go to stderr; a failed check exits 1
pvpython "$here/check.py" short.h5
