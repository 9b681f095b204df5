#!/bin/sh
# early.sh: a scenario whose first runs end early (a callback returning false, a caught error),
# checkpointed between runs and during a later one, and resumed with `bilayer resume`: the
# resumed run ends with the bits of the run never stopped (before, the replay skipped each early
# run to its last step: the resume ended 1000 s late).
#   tests/resume/early.sh BILAYER_BINARY TESTS_DIR
bilayer=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$2" && pwd)
cd "$(mktemp -d)" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
for where in during between; do
  rm -f early.ck.h5
  "$bilayer" scenario "$here/early.lua" where=$where > full.txt 2>&1 || fail "the run: $(cat full.txt)"
  [ -f early.ck.h5 ] || fail "$where: no checkpoint written"
  "$bilayer" resume early.ck.h5 > resumed.txt 2>&1 || fail "$where: the resume: $(cat resumed.txt)"
  want=$(grep '^final' full.txt) got=$(grep '^final' resumed.txt)
  [ -n "$want" ] && [ "$want" = "$got" ] || fail "checkpoint $where: resumed '$got', never stopped '$want'"
  grep -q 'first run stopped at t = 0.030' resumed.txt || fail "$where: the replay's first run: $(cat resumed.txt)"
  grep -q 'second run ended at t = 0.090' resumed.txt || fail "$where: the replay's second run: $(cat resumed.txt)"
  # the run's own checkpoint (during) is marked finished with the scenario's end, and the
  # resume says its rest ran again; sim:checkpoint's (between) is the script's to name
  if [ $where = during ]; then
    grep -q "note: the run that wrote 'early.ck.h5' (at step [0-9]*) had gone on to the end" resumed.txt ||
      fail "no note that the run had finished: $(cat resumed.txt)"
  else
    grep -q "had gone on to the end" resumed.txt && fail "between: a note for sim:checkpoint's file"
  fi
  echo "ok: checkpoint $where runs: $got (the same bits as never stopped)"
done
