#!/bin/sh
# kill9.sh: SIGKILL a writing run at a random moment, ROUNDS times; after each, the output file
# must be readable (bilayer export reads every frame) and the run must resume from its last
# periodic checkpoint (bilayer.restore, then 100 more steps).
#   tests/stress/kill9.sh [BUILD_DIR]   env: ROUNDS=20
build=${1:-build}
bilayer=$(cd "$build" && pwd)/bilayer
ROUNDS=${ROUNDS:-20}
cd "$(mktemp -d)" || exit 1
cat > run.lua <<'LUA'
local sim, heavy, light = bilayer.baseline{nx = 24, ny = 24}
sim:output{file = "run.h5", interval = 0.005, flush = 0.2, overwrite = true}
sim:observe("velocity", {species = light})
sim:run{time = 1000, checkpoint = {file = "run.ck.h5", interval = 0.02}}
LUA
cat > resume.lua <<'LUA'
local sim = bilayer.restore("run.ck.h5")
local t = sim.time
sim:run{steps = 100}
print(string.format("resumed at t = %.3f s", t))
LUA
fails=0
for r in $(seq "$ROUNDS"); do
  rm -f run.h5 run.ck.h5 run.dump
  "$bilayer" scenario run.lua > /dev/null 2>&1 &
  pid=$!
  sleep "$(awk -v s="$r" 'BEGIN {srand(s); printf "%.2f", 1 + 3 * rand()}')"
  kill -9 "$pid"; wait "$pid" 2>/dev/null
  if "$bilayer" export run.h5 run.dump > /dev/null 2>&1 && out=$("$bilayer" scenario resume.lua 2>&1); then
    echo "ok    round $r: run.h5 readable ($(grep -c TIMESTEP run.dump) frames), $out"
  else
    echo "FAIL  round $r: $(ls -la run.h5 run.ck.h5 2>&1 | tr '\n' ' ') $out"
    fails=$((fails + 1))
  fi
done
echo "$ROUNDS kills, $fails failures"
[ "$fails" = 0 ]
