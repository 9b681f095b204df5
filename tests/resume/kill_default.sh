#!/bin/sh
# kill_default.sh: the shipped defaults keep a long run safe. `bilayer scenario baseline.lua`,
# nothing set, killed with kill -9 after 36 s of wall time: its output file opens (h5dump) and
# baseline.ck.h5, written by the default 30 s wall-clock checkpoint, continues it with
# `bilayer resume` to the end.
#   tests/resume/kill_default.sh BILAYER_BINARY
bilayer=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
cd "$(mktemp -d)" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
"$bilayer" scenario baseline.lua time=6 > run.out 2> run.err &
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
echo "killed after 36 s; $at"
grep "F = \|particle-steps" resume.out
echo "ok: a kill -9 of a default run loses at most 30 s"
