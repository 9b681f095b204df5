#!/bin/sh
# plain.sh: a run with nothing attached, stopped by SIGINT and resumed with `bilayer resume`,
# ends with the bits of the same run never stopped, at one and two threads: the interrupt must
# not land between a step and the next step's first half, which such a run's steps do together.
#   tests/resume/plain.sh BILAYER_BINARY TESTS_DIR
bilayer=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$2" && pwd)
cd "$(mktemp -d)" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
for threads in 1 2; do
  rm -f started.txt plain.ck.h5
  "$bilayer" scenario "$here/plain.lua" threads=$threads > full.txt 2>&1 || fail "the run: $(cat full.txt)"
  rm -f started.txt plain.ck.h5
  timeout 300 "$bilayer" scenario "$here/plain.lua" threads=$threads > stopped.txt 2>&1 &
  pid=$!
  until [ -f started.txt ]; do
    kill -0 $pid 2> /dev/null || fail "the run ended before it started: $(cat stopped.txt)"
    sleep 0.02
  done
  sleep 0.5
  kill -INT $pid
  wait $pid
  st=$?
  [ $st = 130 ] || fail "status $st after SIGINT (want 130): $(cat stopped.txt)"
  at=$(grep -o 'interrupted at t = [^;]*' stopped.txt | head -1)
  [ -n "$at" ] || fail "no interrupt message: $(cat stopped.txt)"
  "$bilayer" resume plain.ck.h5 > resumed.txt 2>&1 || fail "the resume: $(cat resumed.txt)"
  want=$(grep '^final' full.txt) got=$(grep '^final' resumed.txt)
  [ -n "$want" ] && [ "$want" = "$got" ] || fail "$threads thread(s): resumed '$got', never stopped '$want'"
  echo "ok: $threads thread(s), $at, resumed: $got (the same bits as never stopped)"
done
