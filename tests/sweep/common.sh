# SPDX-License-Identifier: GPL-3.0-or-later
# common.sh: what the engine tests share (sourced): the bilayer command, a work folder removed at
# the end, fail(), and the checks that a study's summaries equal the local run's bit for bit.
bilayer=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d /tmp/bilayer-sweep-test.XXXXXX)
chmod 755 "$work"
cd "$work" || exit 1
fail() { echo "FAIL: $*" >&2; exit 1; }
ok() { echo "ok: $*"; }

# every task's summary in study $1 is byte-identical to the local study's ($2)
same_summaries() {
  local n=0 f
  for f in "$2"/task*.summary.lua; do
    cmp -s "$f" "$1/$(basename "$f")" || fail "$1/$(basename "$f") differs from the local run's"
    n=$((n + 1))
  done
  [ $n = 4 ] || fail "$2 has $n summaries, not 4"
  # the collected tables agree too, but for the wall time
  for d in "$1" "$2"; do
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "wall_s") w = i }
             { $w = ""; print }' "$d/results.csv" >"$d/results.nowall"
  done
  cmp -s "$1/results.nowall" "$2/results.nowall" || fail "$1/results.csv differs from $2's"
  ok "$1: the 4 summaries and the results table equal the local run's bit for bit"
}

# the reference of a resumed task: its point run continuously, here, with the same arguments
continuous_summary() { # $1 task prefix, $2 the summary file to write
  cat >"$work/args.lua" <<LUA
for _, task in ipairs(bilayer.load_table("$(dirname "$1")/manifest.lua").tasks) do
  if task.prefix == "$1" then
    for k = 1, #task.args do print((task.args[k]:gsub("^output=.*", "output=$work/continuous.h5"))) end
  end
end
LUA
  local args
  mapfile -t args < <("$bilayer" scenario "$work/args.lua")
  [ ${#args[@]} -gt 2 ] || fail "no task $1 in its manifest"
  BILAYER_SUMMARY=$2 "$bilayer" "${args[@]}" >"$work/continuous.log" 2>&1 ||
    fail "the continuous run failed: $(tail -n 3 "$work/continuous.log")"
}

# field of a marker (a Lua table file, one field a line): `field FILE resumed` -> true
field() { sed -n "s/^ *\[\"$2\"\]=\(.*\),$/\1/p" "$1"; }

# the local reference: the study run with --on local
local_reference() {
  "$bilayer" sweep "$here/study.lua" dir=local --on local >local.out 2>&1 ||
    fail "the local study failed: $(tail -n 5 local.out)"
}

# running_task DIR: the prefix (DIR/taskNNNN) of the first task of DIR to start, 1.5 s after it
# started, so that a kill or a cancel finds it running with its checkpoint on the way
running_task() {
  for _ in $(seq 150); do
    started=$(ls "$1"/task*.started 2>/dev/null | head -n 1)
    [ -n "$started" ] && break
    sleep 0.1
  done
  [ -n "$started" ] || fail "no task of $1 started"
  sleep 1.5
  echo "${started%.started}"
}
