#!/bin/sh
# coverage.sh: line coverage of src/ by the fuzzers' corpora, replayed through a clang
# source-based coverage build (build-cov: -fprofile-instr-generate -fcoverage-mapping).
#   tests/fuzz/coverage.sh [OPTIONS_CORPUS] [FILES_CORPUS]   (default: the committed seeds and
#   regressions; run.sh leaves its corpus in the work folder it prints)
set -e
root=$(cd "$(dirname "$0")/../.." && pwd)
opts=${1:-$root/tests/fuzz/options/seeds} files=${2:-$root/tests/fuzz/files/seeds}
flags="-fprofile-instr-generate -fcoverage-mapping"
CC=clang cmake -S "$root" -B "$root/build-cov" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS=-fprofile-instr-generate > /dev/null
cmake --build "$root/build-cov" -j2 --target fuzz_replay > /dev/null
work=$(mktemp -d -p /dev/shm 2>/dev/null || mktemp -d)
cd "$work"
run() { LLVM_PROFILE_FILE="$work/$1-%p.profraw" "$root/build-cov/tests/fuzz_replay" "$@" > /dev/null 2>&1 || true; }
find "$opts" "$root/tests/fuzz/options/regressions" -type f | xargs -n 500 sh -c \
  'LLVM_PROFILE_FILE="'"$work"'/opt-%p.profraw" "'"$root"'/build-cov/tests/fuzz_replay" --options "$@" > /dev/null 2>&1 || true' x
find "$files" "$root/tests/fuzz/files/regressions" -type f | xargs -n 200 sh -c \
  'LLVM_PROFILE_FILE="'"$work"'/files-%p.profraw" ASAN_OPTIONS=allocator_may_return_null=1 "'"$root"'/build-cov/tests/fuzz_replay" --files "$@" > /dev/null 2>&1 || true' x
run crafted --crafted "$root/tests/fuzz/files/seeds"
llvm-profdata merge -sparse "$work"/*.profraw -o "$work/all.profdata"
llvm-cov report "$root/build-cov/tests/fuzz_replay" -instr-profile="$work/all.profdata" \
  $(find "$root/src" -name "*.c" | sort) | sed "s|$root/||"
echo "profile in $work/all.profdata"
