#!/bin/sh
# run.sh: fuzzes bilayer with libFuzzer under AddressSanitizer and UBSan, in build-fuzz (clang),
# for a fixed budget of seconds or of executions. Three targets:
#   lua_api  random sequences of API calls with random arguments (script_gen.c)
#   options  a small scene and API calls with hostile option tables (options_gen.c), in-process
#            and fast (a million executions in well under an hour)
#   files    real checkpoint and output files, mutated, through the resume, restore, export and
#            plot readers (files_gen.c)
#   http     raw requests to a live view's HTTP server (http_gen.c), one connection an input
# The whole budget is spent (fork mode, crashes collected, not fatal); every crash, sanitizer
# report, timeout or oversized allocation is written to tests/fuzz/findings/; copy it with the fix
# to the target's regressions folder (tests/fuzz/regressions/, tests/fuzz/options/regressions/,
# tests/fuzz/files/regressions/, tests/fuzz/http/regressions/) and ctest's fuzz.replay* tests run it from then on.
# With FAST=1 the fuzzing runs in build-fuzz-fast, under UBSan only (no AddressSanitizer: about
# twice the executions a second), and the whole corpus it ends with is then replayed under ASan
# and UBSan in build-fuzz, so that a memory error any kept input causes is still reported.
#   [FAST=1] tests/fuzz/run.sh [TARGET=lua_api] [SECONDS=300] [JOBS=1] [RUNS=-1] [CORPUS=a temporary one]
set -e
case ${1:-} in [0-9]*) set -- lua_api "$@" ;; esac # the old form: run.sh SECONDS [JOBS]
target=${1:-lua_api} budget=${2:-300} jobs=${3:-1} runs=${4:--1} perinput_leaks=1
root=$(cd "$(dirname "$0")/../.." && pwd)
case $target in
  lua_api) seeds="$root/tests/fuzz/seeds $root/tests/fuzz/regressions"; len=512 ;;
  options) seeds="$root/tests/fuzz/options/seeds $root/tests/fuzz/options/regressions"; len=256
    # no leak check after every input (it reran a third of them): LeakSanitizer still runs when
    # each job exits, and ctest's replays of the seeds and findings run it after every one
    perinput_leaks=0 ;;
  files) seeds="$root/tests/fuzz/files/seeds $root/tests/fuzz/files/regressions"; len=262144 ;;
  http) seeds="$root/tests/fuzz/http/seeds $root/tests/fuzz/http/regressions"; len=40000 ;;
  *) echo "run.sh: unknown target '$target' (lua_api, options, files, http)" >&2; exit 2 ;;
esac
CC=clang cmake -S "$root" -B "$root/build-fuzz" -DBILAYER_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
cmake --build "$root/build-fuzz" -j2 --target "fuzz_$target" fuzz_replay > /dev/null
fuzzer="$root/build-fuzz/tests/fuzz_$target"
if [ "${FAST:-0}" = 1 ]; then
  CC=clang cmake -S "$root" -B "$root/build-fuzz-fast" -DBILAYER_FUZZ=ON -DBILAYER_FUZZ_ASAN=OFF \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
  cmake --build "$root/build-fuzz-fast" -j2 --target "fuzz_$target" > /dev/null
  fuzzer="$root/build-fuzz-fast/tests/fuzz_$target"
fi
# the harnesses write their files (checkpoints, outputs, the input) to the current folder: tmpfs
work=${5:-$(mktemp -d -p /dev/shm 2>/dev/null || mktemp -d)}
mkdir -p "$work/corpus" "$root/tests/fuzz/findings"
for d in $seeds; do cp "$d"/* "$work/corpus/" 2>/dev/null || true; done
cd "$work"
echo "fuzzing $target for $budget s or $runs runs ($jobs job(s)), work in $work"
status=0
LSAN_OPTIONS=suppressions=$root/tests/fuzz/lsan.supp \
  OMP_WAIT_POLICY=passive ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  "$fuzzer" -max_total_time="$budget" -runs="$runs" -timeout=60 -detect_leaks="$perinput_leaks" \
  -rss_limit_mb=2048 -malloc_limit_mb=1024 -max_len="$len" -close_fd_mask=1 -fork="$jobs" -ignore_crashes=1 -ignore_timeouts=1 \
  -ignore_ooms=1 -print_final_stats=1 \
  -artifact_prefix="$root/tests/fuzz/findings/$target-" corpus > fuzz.log 2>&1 || status=$?
grep -E "^(#[0-9]+.*(DONE|pulse)|stat::number_of_executed_units|stat::peak_rss_mb|==[0-9]+==ERROR|SUMMARY)|INFO: exiting|fuzz: elapsed" fuzz.log | tail -8
echo "corpus: $(ls corpus | wc -l) inputs; findings: $(ls "$root/tests/fuzz/findings" | wc -l) (in tests/fuzz/findings)"
if [ "${FAST:-0}" = 1 ] && [ "$target" != http ]; then
  # the corpus under AddressSanitizer: one process, a leak check at its end
  case $target in lua_api) mode="" ;; *) mode="--$target" ;; esac
  mkdir -p replay && cd replay
  if LSAN_OPTIONS=suppressions=$root/tests/fuzz/lsan.supp ASAN_OPTIONS=allocator_may_return_null=1 \
     OMP_WAIT_POLICY=passive "$root/build-fuzz/tests/fuzz_replay" $mode ../corpus/* > ../replay.log 2>&1; then
    echo "ASan+UBSan replay of the $(ls ../corpus | wc -l) corpus inputs: clean"
  else
    echo "ASan+UBSan replay of the corpus FAILED: $work/replay.log"; grep -m3 "ERROR\|SUMMARY" ../replay.log; status=1
  fi
fi
exit $status
