#!/bin/sh
# interrupt.sh: a run stopped by SIGINT or SIGTERM (the checkpoint it writes on the way out) and
# continued by `bilayer resume` is bit-identical to a run never stopped: final state, observers'
# results and the whole output file (h5diff). Stops at several moments of a Gamma ramp, from the
# engine (a signal during sim:run) and from Lua code (the callback signals its own process).
#   tests/resume/interrupt.sh BILAYER_BINARY TESTS_DIR
bilayer=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$2" && pwd)
cd "$(mktemp -d)" || exit 1
cp "$here/interrupt.lua" .
fail() { echo "FAIL: $*"; exit 1; }
full=$("$bilayer" scenario interrupt.lua tag=full) || fail "uninterrupted run"
echo "uninterrupted: $full"
# one cut: tag, signal, the simulated time after which it is sent (the run writes TAG.t)
cut() {
  tag=$1 sig=$2 at=$3
  "$bilayer" scenario interrupt.lua tag="$tag" > "$tag.out" 2> "$tag.err" &
  pid=$!
  until [ -f "$tag.t" ] && awk -v t="$(cat "$tag.t")" -v a="$at" 'BEGIN { exit !(t + 0 >= a) }'; do
    kill -0 $pid 2> /dev/null || fail "$tag: the run ended before t = $at s"
    sleep 0.02
  done
  kill -"$sig" $pid
  wait $pid
  st=$?
  [ $st = 130 ] || fail "$tag: status $st after SIG$sig (want 130): $(cat "$tag.err")"
  # the signal lands in the engine's step ("interrupted at t = ...") or, now and then on a busy
  # machine, in the Lua callback ("interrupted (SIGINT), in the callback at t = ..."): both stop
  # after a complete step and resume exactly
  grep -Eq "interrupt.lua:[0-9]*: interrupted( \(SIG$sig\), in the callback)? at t = .*continue with: bilayer resume $tag.ck.h5" "$tag.err" ||
    fail "$tag: the message does not say where and how to go on: $(cat "$tag.err")"
  check "$tag" ""
}
# resume the cut run and compare with the uninterrupted one
check() {
  tag=$1
  resumed=$("$bilayer" resume "$tag.ck.h5" $2 2> "$tag.resume.err") || fail "$tag: resume: $(cat "$tag.resume.err")"
  at=$(grep -o "resumed at t = [0-9.e-]* s (step [0-9]*)" "$tag.resume.err")
  grep -q "had gone on to the end" "$tag.resume.err" && fail "$tag: the stopped run's checkpoint was marked finished"
  echo "$tag: $(head -c 200 "$tag.err" | tr '\n' ' ' | sed 's/.*interrupted/interrupted/; s/;.*//'); $at"
  [ "$full" = "$resumed" ] || fail "$tag: final state or results differ: $resumed"
  h5diff -q full.h5 "$tag.h5" /particles || fail "$tag: particle frames differ"
  h5diff -q full.h5 "$tag.h5" /observables || fail "$tag: observer results differ"
}
cut int_early INT 0.3
cut int_mid INT 1.1
cut term_mid TERM 1.6
cut int_late INT 2.2
# from Lua code: the callback sends SIGTERM to its own process at t = 1.2345 s, mid ramp
"$bilayer" scenario interrupt.lua tag=lua sigat=1.2345 > lua.out 2> lua.err
st=$?
[ $st = 130 ] || fail "lua: status $st (want 130): $(cat lua.err)"
grep -q "interrupt.lua:[0-9]*: interrupted (SIGTERM), in the callback at t = 1.235 s.*continue with: bilayer resume lua.ck.h5" lua.err ||
  fail "lua: the message does not say where and how to go on: $(cat lua.err)"
check lua sigat=0
echo "ok: bit-identical after SIGINT and SIGTERM at 5 moments (state, observers, output file)"
