#!/bin/sh
# callback_step.sh: checkpoints written at a callback's step (callback_step.lua): the resumed run
# calls that step's callback, as the run never stopped did after writing the checkpoint, and
# ends with its bits, a callback's stop at that step included.
#   tests/resume/callback_step.sh BILAYER_BINARY TESTS_DIR
bilayer=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$2" && pwd)
cd "$(mktemp -d)" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
for stop in 0 800; do
  rm -f cs.ck.h5
  "$bilayer" scenario "$here/callback_step.lua" stop=$stop > full.txt 2>&1 || fail "stop=$stop: the run: $(cat full.txt)"
  want=$(grep '^final' full.txt)
  # the first run's last checkpoint: step 1600 (its end) or 800 (where its callback stopped it)
  "$bilayer" resume cs.ck.h5 > resumed.txt 2>&1 || fail "stop=$stop: the resume: $(cat resumed.txt)"
  got=$(grep '^final' resumed.txt)
  [ -n "$want" ] && [ "$want" = "$got" ] || fail "stop=$stop: resumed '$got', never stopped '$want'"
  echo "ok: stop=$stop: $got"
done
echo "ok: checkpoints at a callback's step resume with that callback"
# a parameter saved under an alias (e=) overridden under its name (e_n=): taken, not "given
# twice"; the note says the rest ran with the parameters given
rm -f cs.ck.h5
"$bilayer" scenario "$here/callback_step.lua" e=0.7 > full.txt 2>&1 || fail "e=0.7: $(cat full.txt)"
"$bilayer" resume cs.ck.h5 e_n=0.7 > resumed.txt 2>&1 || fail "resume e_n=0.7: $(cat resumed.txt)"
[ "$(grep '^final' full.txt)" = "$(grep '^final' resumed.txt)" ] || fail "e_n=0.7: resumed elsewhere"
grep -q "its rest ran again, with the parameters given here" resumed.txt || fail "the note: $(cat resumed.txt)"
echo "ok: a saved alias overridden by its name"
# a scenario of more than 64 KB (its text is the checkpoint's and the output's provenance, where
# an attribute of that size was lost: "not a checkpoint with a scenario in it")
awk 'BEGIN { for (i = 0; i < 1400; i++) printf "-- a line of padding, %05d, that makes the scenario long\n", i }' > long.lua
cat "$here/callback_step.lua" >> long.lua
[ "$(wc -c < long.lua)" -gt 70000 ] || fail "long.lua is short"
rm -f cs.ck.h5
"$bilayer" scenario long.lua output=long.h5 > full.txt 2>&1 || fail "long: the run: $(cat full.txt)"
"$bilayer" resume cs.ck.h5 > resumed.txt 2>&1 || fail "long: the resume: $(cat resumed.txt)"
[ "$(grep '^final' full.txt)" = "$(grep '^final' resumed.txt)" ] || fail "long: resumed elsewhere"
h5dump -a /parameters/scenario long.h5 | grep -q "padding, 01399" || fail "long: the output lost the scenario's text"
echo "ok: a scenario of $(wc -c < long.lua) bytes: checkpoint and output keep its text; resumed"
