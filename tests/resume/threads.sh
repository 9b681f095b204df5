#!/bin/sh
# threads.sh: SIGINT stops a two-thread run that has nothing attached, whose master already
# moves the plate of the next step while the other thread finishes this one (src/engine/sim.c):
# every thread must see the stop in the same step, or the run hangs at a barrier. The run ends
# with status 130 and the interrupt's message, within the time limit.
#   tests/resume/threads.sh BILAYER_BINARY TESTS_DIR
bilayer=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$2" && pwd)
cd "$(mktemp -d)" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
timeout 120 "$bilayer" scenario "$here/threads.lua" > out.txt 2> err.txt &
pid=$!
until [ -f started.txt ]; do
  kill -0 $pid 2> /dev/null || fail "the run ended before it started: $(cat err.txt)"
  sleep 0.02
done
sleep 0.3
kill -INT $pid
wait $pid
st=$?
[ $st = 124 ] && fail "the interrupted two-thread run hung (killed after 120 s)"
[ $st = 130 ] || fail "status $st after SIGINT (want 130): $(cat err.txt)"
grep -q "interrupted at t = " err.txt || fail "no interrupt message: $(cat err.txt)"
echo "ok: a two-thread run stopped by SIGINT: $(grep -o 'interrupted at t = [^;]*' err.txt | head -1)"
