#!/bin/sh
# run.sh: a run checkpointed at step k and continued by `bilayer resume` is bit-identical to an
# uninterrupted run: final state, observers' results and the whole output file (h5diff), with a
# Gamma ramp in progress at the checkpoint. Also: a resumed scenario whose parameters no longer
# reach the checkpoint is an error.
#   tests/resume/run.sh BILAYER_BINARY TESTS_DIR
bilayer=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$2" && pwd)
cd "$(mktemp -d)" || exit 1
cp "$here/ramp.lua" .
fail() { echo "FAIL: $*"; exit 1; }
full=$("$bilayer" scenario ramp.lua tag=full) || fail "uninterrupted run"
"$bilayer" scenario ramp.lua tag=cut die=0.237 > /dev/null
[ $? = 3 ] || fail "the cut run did not end at t = 0.237 s"
[ -f cut.ck.h5 ] || fail "no checkpoint"
cp cut.ck.h5 first.ck.h5
resumed=$("$bilayer" resume cut.ck.h5 die=0 2> resume.err) || fail "resume: $(cat resume.err)"
grep -q "resumed at t = 0.2 s (step 20000)" resume.err || fail "resume did not say where: $(cat resume.err)"
echo "uninterrupted: $full"
echo "resumed:       $resumed"
[ "$full" = "$resumed" ] || fail "final state or results differ"
h5diff full.h5 cut.h5 /particles || fail "particle frames differ"
h5diff full.h5 cut.h5 /observables || fail "observer results differ"
# a checkpoint beyond the script's runs (time shortened on the command line)
# (and its output, which the resume would continue, left as it was)
before=$(md5sum < cut.h5)
"$bilayer" resume first.ck.h5 die=0 tag=cut time=0.05 > /dev/null 2> short.err && fail "resume past a changed scenario passed"
grep -q "ended before reaching step 20000" short.err || fail "short resume: $(cat short.err)"
[ "$(md5sum < cut.h5)" = "$before" ] || fail "the refused resume changed the output"
# another output name: the output to continue is not there
"$bilayer" resume first.ck.h5 die=0 tag=short > /dev/null 2> short.err && fail "resume into another output passed"
grep -q "the output 'short.h5' to continue is not here (other parameters?)" short.err || fail "another output: $(cat short.err)"
if "$bilayer" resume ramp.lua > /dev/null 2> bad.err; then fail "resume of a non-checkpoint passed"; fi
grep -q "not a checkpoint" bad.err || fail "resume of a Lua file: $(cat bad.err)"
echo "ok: bit-identical after resume (state, observers, output file)"
