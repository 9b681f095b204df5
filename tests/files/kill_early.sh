#!/bin/sh
# kill_early.sh BILAYER: the baseline with the shipped output defaults (a frame every 0.05 s of
# simulated time, the file flushed every 10 s of wall time) killed with SIGKILL about 2 s after
# its start still leaves a file that opens (h5dump) with its structure and provenance; killed
# 12 s after, past the first flush, the file holds every frame from the first on. Export and
# plot either work or fail in one line.
bilayer=$1 fails=0
cd "$(mktemp -d)" || exit 1
fail() { echo "FAIL  $*"; fails=$((fails + 1)); }

# kill_after S: starts the run, waits for k.h5 to appear (setup takes a while in the ASan build),
# SIGKILLs the run S seconds later
kill_after() {
  rm -f k.h5 k.xmf k.dump k_*.png
  "$bilayer" scenario baseline.lua time=30 output=k.h5 > run.log 2>&1 &
  pid=$! waited=0
  while [ ! -e k.h5 ] && [ "$waited" -lt 300 ]; do sleep 0.1; waited=$((waited + 1)); done
  sleep "$1"
  kill -9 "$pid"; wait "$pid" 2> /dev/null
}

# readable WHEN: h5dump opens the file and sees its particle datasets and provenance
readable() {
  if h5dump -H k.h5 > header.txt 2> h5dump.err && grep -q 'DATASET "value"' header.txt &&
     grep -q 'ATTRIBUTE "scenario"' header.txt; then
    echo "ok    $1: h5dump -H opens k.h5 ($(wc -c < k.h5) bytes)"
  else
    fail "$1: h5dump -H k.h5: $(head -3 h5dump.err)"
  fi
}

# frames_ok: the dump's frames start at the first step and follow each other without a gap
# (baseline.lua writes a frame every 0.05 s: 5000 steps of 1e-5 s)
frames_ok() {
  awk '/ITEM: TIMESTEP/ {getline; if (n++ ? $1 <= prev || $1 - prev > 5000 : $1 > 1) bad = 1; prev = $1}
       END {exit bad || n == 0}' k.dump
}

kill_after 1
readable "killed at 2 s"
out=$("$bilayer" export k.h5 2>&1); st=$?
if [ $st = 1 ] && [ "$out" = "bilayer: export: 'k.h5' holds no particle frames yet" ]; then
  echo "ok    killed at 2 s: $out"
elif [ $st = 0 ] && frames_ok; then echo "ok    killed at 2 s: export wrote $(grep -c TIMESTEP k.dump) frames"
else fail "killed at 2 s: export -> $st: $out"; fi
out=$("$bilayer" plot k.h5 2>&1); st=$?
if [ $st = 1 ] && [ "$out" = "bilayer: plot: 'k.h5' holds no frames and no results yet" ]; then
  echo "ok    killed at 2 s: $out"
elif [ $st = 0 ] && [ -s k_top_view.png ]; then echo "ok    killed at 2 s: plot drew k_top_view.png"
else fail "killed at 2 s: plot -> $st: $out"; fi

kill_after 12
readable "killed at 12 s"
if "$bilayer" export k.h5 > /dev/null 2> export.err && frames_ok; then
  echo "ok    killed at 12 s: export wrote $(grep -c TIMESTEP k.dump) frames, from the first, no gap"
else
  fail "killed at 12 s: export: $(cat export.err) steps: $(grep -A1 TIMESTEP k.dump 2> /dev/null |
    grep -v -e -- -e ITEM | tr '\n' ' ')"
fi
if "$bilayer" plot k.h5 > /dev/null 2> plot.err && [ -s k_top_view.png ]; then
  echo "ok    killed at 12 s: plot drew k_top_view.png"
else fail "killed at 12 s: plot: $(cat plot.err)"; fi
echo "$fails failed"
[ "$fails" = 0 ]
