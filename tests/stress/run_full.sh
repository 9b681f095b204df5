#!/bin/sh
# run_full.sh: the whole stress suite (every axis, 3 s bilayer runs, 1e7 steps), its table
# written to docs/stability_table.md (quoted by docs/stability.md). About 10 minutes here.
#   tests/stress/run_full.sh [BUILD_DIR]
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
cd "$(mktemp -d)" || exit 1
LUA_PATH="$root/tests/lib/?.lua;$root/tests/physics/?.lua;;" "$build/bilayer" scenario "$root/tests/stress/stress.lua" \
  table="$root/docs/stability_table.md"
