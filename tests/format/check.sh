#!/bin/sh
# check.sh SOURCE_DIR: the C code is formatted as .clang-format says (clang-format --dry-run
# --Werror over src/, examples/, tests/unit/, tests/fuzz/); a file that drifts fails the test
# with the places clang-format would change. Fix with: clang-format -i FILES.
root=$(cd "$1" && pwd)
command -v clang-format > /dev/null || { echo "FAIL: clang-format is not installed (apt-get install clang-format)"; exit 1; }
cd "$root" || exit 1
files=$(ls src/*/*.[ch] examples/*.c tests/unit/*.c tests/fuzz/*.[ch] 2>/dev/null)
if ! clang-format --dry-run --Werror $files 2> drift.txt; then
  head -40 drift.txt
  echo "FAIL: $(grep -c 'error:' drift.txt) place(s) differ from .clang-format (clang-format -i <file>)"
  rm -f drift.txt
  exit 1
fi
rm -f drift.txt
echo "ok: $(echo "$files" | wc -w) C files formatted as .clang-format says"
