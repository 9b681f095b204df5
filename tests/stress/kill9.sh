#!/bin/sh
# kill9.sh: SIGKILL a writing run at a random moment, ROUNDS times; after each, the output file
# must be readable (bilayer export reads every frame) and the run must resume from its last
# periodic checkpoint (bilayer resume: 100 more steps, the output file continued, readable, and
# holding every frame up to the checkpoint).
#   tests/stress/kill9.sh [BUILD_DIR]   env: ROUNDS=20
build=${1:-build}
bilayer=$(cd "$build" && pwd)/bilayer
ROUNDS=${ROUNDS:-20}
cd "$(mktemp -d)" || exit 1
cat > run.lua <<'LUA'
local sim, heavy, light = bilayer.baseline{nx = 24, ny = 24}
sim:output{file = "run.h5", interval = 0.005, flush = 0.2, overwrite = true}
sim:observe("velocity", {species = light})
local stop, calls = param("stop", 0), 0  -- stop=N: end N callbacks (10 steps each) after the start
sim:run{time = 1000, checkpoint = {file = "run.ck.h5", interval = 0.02}, every = 10,
        callback = function() calls = calls + 1; return stop == 0 or calls < stop end}
print(string.format("ran to t = %.4f s", sim.time))
LUA
fails=0
for r in $(seq "$ROUNDS"); do
  rm -f run.h5 run.ck.h5 run.dump
  "$bilayer" scenario run.lua > /dev/null 2>&1 &
  pid=$!
  sleep "$(awk -v s="$r" 'BEGIN {srand(s); printf "%.2f", 1 + 3 * rand()}')"
  kill -9 "$pid"; wait "$pid" 2>/dev/null
  # and no frame before the checkpoint is missing: frames every 0.005 s up to the resumed time
  if "$bilayer" export run.h5 run.dump > /dev/null 2>&1 && frames=$(grep -c TIMESTEP run.dump) &&
     out=$("$bilayer" resume run.ck.h5 stop=10 2>&1) && "$bilayer" export run.h5 run.dump --overwrite > /dev/null 2>&1 &&
     t=$(echo "$out" | sed -n 's/.*resumed at t = \([0-9.e+-]*\) s.*/\1/p') &&
     [ "$(grep -c TIMESTEP run.dump)" -ge "$(awk -v t="$t" 'BEGIN {printf "%d", t / 0.005 + 1 - 1e-6}')" ]; then
    echo "ok    round $r: run.h5 readable ($frames frames), $(echo "$out" | grep resumed | sed 's/bilayer: //'), continued to $(grep -c TIMESTEP run.dump) frames"
  else
    echo "FAIL  round $r: $(ls -la run.h5 run.ck.h5 2>&1 | tr '\n' ' ') $out"
    fails=$((fails + 1))
  fi
done
echo "$ROUNDS kills, $fails failures"
[ "$fails" = 0 ]
