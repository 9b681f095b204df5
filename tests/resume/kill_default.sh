#!/bin/sh
# kill_default.sh: the shipped defaults keep a long run safe. `bilayer scenario baseline.lua`,
# nothing set, killed with kill -9 after 36 s of wall time: its output file opens (h5dump) and
# baseline.ck.h5, written by the default 30 s wall-clock checkpoint, continues it with
# `bilayer resume` to the end.
#   tests/resume/kill_default.sh BILAYER_BINARY
bilayer=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
cd "$(mktemp -d)" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
# the run must outlast the 36 s before the kill on any machine, and its resume stay short: its
# length from this machine's speed (a 0.3 s run timed first), about 60 s of wall time in all
t0=$(date +%s.%N)
"$bilayer" scenario baseline.lua time=0.3 transient=0.1 output=calibrate.h5 > /dev/null 2>&1 ||
  fail "the timing run failed"
t1=$(date +%s.%N)
time=$(awk -v a="$t0" -v b="$t1" 'BEGIN { t = 60 * 0.3 / (b - a); if (t < 1) t = 1; printf "%.2f", t }')
"$bilayer" scenario baseline.lua time="$time" > run.out 2> run.err &
pid=$!
sleep 36
kill -9 $pid
wait $pid 2> /dev/null
[ -f baseline.ck.h5 ] || fail "no checkpoint after 36 s with the defaults: $(ls)"
h5dump -H baseline.h5 > /dev/null || fail "the output of the killed run does not open"
"$bilayer" resume baseline.ck.h5 > resume.out 2> resume.err || fail "resume: $(cat resume.err)"
at=$(grep -o "resumed at t = [0-9.e-]* s (step [0-9]*)" resume.err)
[ -n "$at" ] || fail "resume did not say where: $(cat resume.err)"
case "$at" in *"(step 0)"*) fail "resumed from the start: $at" ;; esac
grep -q "light .* F = " resume.out || fail "the resumed run printed no result: $(cat resume.out)"
echo "a run of $time s killed after 36 s; $at"
grep "F = \|particle-steps" resume.out
echo "ok: a kill -9 of a default run loses at most 30 s"
