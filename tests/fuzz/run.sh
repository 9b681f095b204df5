#!/bin/sh
# run.sh: fuzzes the Lua API with libFuzzer for a fixed budget: random sequences of API calls
# with random arguments (script_gen.c), under AddressSanitizer and UBSan, in build-fuzz (clang).
# The whole budget is spent (fork mode, crashes collected, not fatal); every crash, sanitizer
# report or timeout is written to tests/fuzz/findings/; copy it to
# tests/fuzz/regressions/ with the fix, and ctest's fuzz.replay runs it from then on.
#   tests/fuzz/run.sh [SECONDS=300] [JOBS=1]
set -e
budget=${1:-300} jobs=${2:-1}
root=$(cd "$(dirname "$0")/../.." && pwd)
CC=clang cmake -S "$root" -B "$root/build-fuzz" -DBILAYER_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
cmake --build "$root/build-fuzz" -j2 --target fuzz_lua_api > /dev/null
work=$(mktemp -d)
mkdir -p "$work/corpus" "$root/tests/fuzz/findings"
cp "$root"/tests/fuzz/seeds/* "$work/corpus/"
cp "$root"/tests/fuzz/regressions/* "$work/corpus/" 2>/dev/null || true
cd "$work"
echo "fuzzing the Lua API for $budget s ($jobs job(s)), work in $work"
status=0
ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  "$root/build-fuzz/tests/fuzz_lua_api" -max_total_time="$budget" -timeout=60 -rss_limit_mb=4096 \
  -max_len=512 -fork="$jobs" -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -print_final_stats=1 \
  -artifact_prefix="$root/tests/fuzz/findings/" corpus > fuzz.log 2>&1 || status=$?
grep -E "^(#[0-9]+.*(DONE|pulse)|stat::number_of_executed_units|stat::peak_rss_mb|==[0-9]+==ERROR|SUMMARY)" fuzz.log | tail -8
echo "corpus: $(ls corpus | wc -l) inputs; findings: $(ls "$root/tests/fuzz/findings" | wc -l) (in tests/fuzz/findings)"
exit $status
