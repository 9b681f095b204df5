#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# sweep_overhead.sh BILAYER [N=100] [ROUNDS=1]: the cost per task of each engine of bilayer
# sweep: N tiny tasks (bouncing_ball.lua, 1 ms simulated) run 2 at a time by xargs -P 2 (the
# bare processes), bilayer sweep --on local, --on parallel, and --on slurm on a one-node
# cluster of this host (tests/sweep/slurm_cluster.sh; root), one array task per task and 10
# per array task; the engines alternated ROUNDS times. Prints `SWEEP engine wall_s per_task_ms
# overhead_ms` lines: overhead = (wall - bare wall) / N * 2, core-milliseconds per task.
bilayer=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
n=${2:-100}
rounds=${3:-1}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d /tmp/bilayer-sweep-bench.XXXXXX)
chmod 755 "$work"
cd "$work" || exit 1
. "$here/../tests/sweep/slurm_cluster.sh"
trap 'stop_cluster; rm -rf "$work"' EXIT
start_cluster "$work/cluster" || exit 1
cat >tiny.lua <<LUA
local dir = param("dir", "s")
local points = {}
for k = 1, $n do points[k] = {e_n = 0.5 + k * 1e-4} end
bilayer.sweep{scenario = "bouncing_ball.lua", points = points, dir = dir, args = {"time=0.001"}}
LUA
now() { date +%s.%N; }
bare() {
  for k in $(seq "$n"); do echo "e_n=$(echo "0.5 + $k * 0.0001" | bc -l)"; done |
    xargs -P 2 -I{} "$bilayer" scenario bouncing_ball.lua {} time=0.001 >/dev/null
}
wait_jobs() { while [ -n "$(squeue -h -o %i)" ]; do sleep 0.2; done; }
run() { # $1 name; the rest: the command
  local name=$1 t0 t1; shift
  rm -rf "$work/$name"
  t0=$(now)
  "$@" >"$work/$name.out" 2>&1 || { echo "$name failed: $(tail -n 3 "$work/$name.out")"; exit 1; }
  t1=$(now)
  echo "$name $(echo "$t1 - $t0" | bc -l)"
}
slurm() { "$bilayer" sweep tiny.lua dir="$1" --on slurm --per-task "$2" && wait_jobs; }
for r in $(seq "$rounds"); do
  run bare bare
  run local "$bilayer" sweep tiny.lua dir=local --on local
  run parallel "$bilayer" sweep tiny.lua dir=parallel --on parallel
  run slurm1 slurm slurm1 1
  run slurm10 slurm slurm10 10
done | tee times.txt
awk -v n="$n" '$1 == "bare" { bare += $2; nb++ } { sum[$1] += $2; cnt[$1]++ }
  END { b = bare / nb
        for (e in sum) { w = sum[e] / cnt[e]
          printf "SWEEP %s %.2f %.1f %.1f\n", e, w, 1000 * w / n, 2000 * (w - b) / n } }' times.txt
"$bilayer" sweep status "$work/slurm1" | head -n 1
