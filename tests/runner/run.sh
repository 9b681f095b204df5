#!/bin/sh
# run.sh BILAYER DIR: `bilayer test` over a folder of passing, failing, skipping, crashing and
# hanging tests: one line each, the summary line, the status, JUnit XML, parameters passed on.
bilayer=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
cases=$(cd "$2" && pwd)/cases
cd "$(mktemp -d)" || exit 1
fail() { echo "FAIL: $*"; cat out.txt; exit 1; }
mkdir suite
for c in pass fail skip crash slow; do cp "$cases/$c.lua" "suite/${c}_test.lua"; done
cp "$cases/params.lua" suite/not_collected.lua
"$bilayer" test suite -j 2 --timeout 3 --junit report.xml > out.txt 2>&1
st=$?
cat out.txt
cp out.txt suite.out
[ $st = 1 ] || fail "status $st (want 1)"
grep -q "^1 passed, 3 failed, 1 skipped (1 timed out) (1 crashed) in " out.txt || fail "summary line"
grep -q "^FAIL .*fail_test.lua" out.txt || fail "the failing test"
grep -q "FAIL  light F at c = 0.3: 3.25 +- 0.03, expected 3.11 (4.67 sigma, limit 3)  \[.*fail_test.lua:3\]" out.txt ||
  fail "the failed check does not name its file and line"
grep -q "^CRASH .*crash_test.lua.*crashed by signal 6" out.txt || fail "the crash"
grep -q "^TIMEOUT .*slow_test.lua.*time limit" out.txt || fail "the time limit"
grep -q "^skip .*skip_test.lua" out.txt && grep -q "needs 4 threads" out.txt || fail "the skip and its reason"
grep -q not_collected out.txt && fail "a file not named *_test.lua was run"
/usr/bin/python3 -c "
import xml.etree.ElementTree as E, sys
s = E.parse('report.xml').getroot().find('testsuite')
a = s.attrib
assert (a['tests'], a['failures'], a['errors'], a['skipped']) == ('5', '1', '2', '1'), a
assert len(s.findall('testcase')) == 5
" || fail "JUnit XML"
# a test that forgets T.finish() is finished at its end: a failed check fails it (it passed)
grep -v 'finish()' "$cases/fail.lua" > unfinished_test.lua
"$bilayer" test unfinished_test.lua > out.txt 2>&1 && fail "a failed check without T.finish() passed"
grep -q "^0 passed, 1 failed in" out.txt && grep -q "1 of 1 check(s) failed (at .*unfinished_test.lua:3)" out.txt ||
  fail "the unfinished test's summary"
grep -v 'finish()' "$cases/pass.lua" > unfinished_test.lua
"$bilayer" test unfinished_test.lua > out.txt 2>&1 || fail "a passing test without T.finish() failed"
# files given explicitly run whatever their name; name=value reaches every test
"$bilayer" test "$cases/params.lua" c=0.4 > out.txt 2>&1 || fail "parameters"
grep -q "^1 passed, 0 failed in" out.txt || fail "parameters summary"
"$bilayer" test --timeout x > out.txt 2>&1; [ $? = 2 ] || fail "a bad option is a usage error"
"$bilayer" test empty_dir_that_does_not_exist > out.txt 2>&1; [ $? = 1 ] || fail "a missing folder"
# Ctrl-C (SIGINT to the runner): the running test is stopped and said to be interrupted, not
# timed out (it had been reported as TIMEOUT "stopped at the time limit"); status 130
mkdir slow && cp "$cases/slow.lua" slow/slow_test.lua
"$bilayer" test slow --timeout 60 > out.txt 2>&1 &
runner=$!
sleep 1.5
kill -INT $runner
wait $runner
st=$?
[ $st = 130 ] || fail "status $st after Ctrl-C (want 130)"
grep -q "^STOPPED .*slow_test.lua.*: interrupted" out.txt || fail "the interrupted test"
grep -q "^0 passed, 1 failed (1 interrupted) in " out.txt || fail "the summary after Ctrl-C"
grep -q TIMEOUT out.txt && fail "an interrupted test reported as timed out"
# the folders kept for the failed cases, named in the report, are this test's to remove
grep -o "its folder: [^)]*" out.txt suite.out 2>/dev/null | sed 's/.*its folder: //' | xargs -r rm -rf
echo "ok: bilayer test"
