#!/bin/sh
# refused.sh: a resume that is refused (the scenario run with another parameter builds another
# scene) must leave the output as it was, byte for byte, and say why in one line; a resume
# then made as it should be ends with the output of the run never stopped, frame for frame.
# (Before, the refused resume had cut the output back to the checkpoint's frames and rewritten
# its parameters, and printed a second error.)
#   tests/resume/refused.sh BILAYER_BINARY TESTS_DIR
bilayer=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$2" && pwd)
cd "$(mktemp -d)" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
frames() { h5dump -d /particles/light/position/value -d /particles/heavy/velocity/step "$1" | grep -v HDF5; }
"$bilayer" scenario "$here/refused.lua" > full.txt 2>&1 || fail "the run: $(cat full.txt)"
[ -f refused.ck.h5 ] || fail "no checkpoint written"
frames refused.h5 > want.txt
before=$(md5sum < refused.h5)
"$bilayer" resume refused.ck.h5 c=0.5 > refused.txt 2>&1
st=$?
[ $st = 1 ] || fail "the refused resume exited $st (want 1): $(cat refused.txt)"
grep -qE "different number of particles|holds another scene" refused.txt || fail "no reason given: $(cat refused.txt)"
[ "$(md5sum < refused.h5)" = "$before" ] || fail "the refused resume changed the output"
[ "$(grep -vc '^bilayer: resuming' refused.txt)" = 1 ] || fail "not one error line: $(cat refused.txt)"
echo "ok: refused ($(grep -v '^bilayer: resuming' refused.txt | cut -c1-90)...), the output untouched"
# from another directory: the output is not there (a new file would hold the later frames
# alone), or a file of that name is another run's (another coverage): refused, nothing written
mkdir elsewhere && cd elsewhere || exit 1
"$bilayer" resume ../refused.ck.h5 > away.txt 2>&1 && fail "a resume away from the output passed"
grep -q "to continue is not here: resume in the directory the run was started in ($(cd .. && pwd))" away.txt || fail "away: $(cat away.txt)"
[ ! -e refused.h5 ] || fail "a resume away from the output made a new one"
"$bilayer" scenario "$here/refused.lua" c=0.5 > other.txt 2>&1 || fail "the other run: $(cat other.txt)"
other=$(md5sum < refused.h5)
"$bilayer" resume ../refused.ck.h5 > away.txt 2>&1 && fail "a resume into another run's output passed"
grep -q "the output 'refused.h5' holds another scene" away.txt || fail "foreign: $(cat away.txt)"
[ "$(md5sum < refused.h5)" = "$other" ] || fail "the resume changed another run's output"
cd .. || exit 1
echo "ok: resumed elsewhere: refused, with the run's directory named; another run's file untouched"
"$bilayer" resume refused.ck.h5 > resumed.txt 2>&1 || fail "the resume: $(cat resumed.txt)"
frames refused.h5 > got.txt
cmp -s want.txt got.txt || fail "the resumed output differs from the run never stopped"
echo "ok: resumed as it was: the output's frames are the run's ($(grep -c '^ *(' got.txt) rows)"
