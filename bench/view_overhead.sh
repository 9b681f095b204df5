#!/bin/sh
# view_overhead.sh [BILAYER] [ROUNDS=3] [TIME=0.2]: what the live view costs the baseline run
# (docs/view.md): the baseline with no view, with a view and one watcher, with three (curl on
# the event stream is a watcher), alternated round by round. Per run: the CPU time of the
# bilayer process (all its threads, the server's included: perf stat's task-clock), which other
# users of a shared machine disturb little, and the wall time, which they disturb a lot; the
# ratios to the no-view run of the same round, then their medians. (Instruction counts would be
# better still; this machine's perf has no hardware counters.) Two direct figures, which other
# users disturb least: the CPU time the simulation thread spent making frames (the view's
# /status, making_seconds) over the main thread's CPU time, and the CPU time of the server's
# threads (every thread but the main one, from /proc) over the whole process's.
bilayer=${1:-./build/bilayer} rounds=${ROUNDS:-${2:-3}} time=${TIME:-${3:-0.2}}
bilayer=$(cd "$(dirname "$bilayer")" && pwd)/$(basename "$bilayer")
work=$(mktemp -d) && cd "$work" || exit 1
# CPU seconds of the main thread and of the others of process $1, from /proc (ticks of 1/100 s)
threads_cpu() {
  for t in /proc/"$1"/task/*; do
    [ -d "$t" ] || continue
    tid=${t##*/}
    sed 's/^.*) //' "$t/stat" 2>/dev/null | awk -v main=$((tid == $1)) '{ print main, ($12 + $13) / 100 }'
  done | awk '{ s[$1] += $2 } END { printf "%.2f %.2f\n", s[1], s[0] }'
}
run() { # run WATCHERS (-1: no view): prints "cpu_seconds wall_seconds frames making main others"
  watchers=$1 view=""
  [ "$watchers" -ge 0 ] && view=view=0
  rm -f err.txt out.txt status.txt # a stale URL would make the watchers miss
  start=$(date +%s.%N)
  perf stat -x, -e task-clock -o perf.txt \
    "$bilayer" scenario baseline.lua time="$time" transient="$(echo "$time / 2" | bc -l)" \
    overwrite=true $view >out.txt 2>err.txt &
  pid=$!
  pids=""
  if [ "$watchers" -gt 0 ]; then
    for _ in $(seq 200); do grep -q 'live view at' err.txt 2>/dev/null && break; sleep 0.05; done
    url=$(grep -o 'http://127.0.0.1:[0-9]*/' err.txt | head -1)
    for _ in $(seq "$watchers"); do curl -sN "${url}events" >/dev/null & pids="$pids $!"; done
    # the frames made, read just before the run ends (the server goes with the process)
    bpid=$(pgrep -P $pid | head -1)
    (while kill -0 $pid 2>/dev/null; do curl -s "${url}status" > status.txt.new 2>/dev/null &&
       mv status.txt.new status.txt && threads_cpu "$bpid" > threads.txt.new &&
       ! grep -q '^0.00' threads.txt.new && mv threads.txt.new threads.txt; sleep 0.5; done) &
  fi
  wait $pid
  end=$(date +%s.%N)
  for p in $pids; do kill "$p" 2>/dev/null; done
  wait
  frames=0 making=0 threads="0 0"
  [ -f status.txt ] && frames=$(sed 's/.*"frames":\([0-9]*\).*/\1/' status.txt) &&
    making=$(sed 's/.*"making_seconds":\([0-9.]*\).*/\1/' status.txt)
  [ -f threads.txt ] && threads=$(cat threads.txt)
  rm -f status.txt threads.txt
  grep -q '^DONE\|particle-steps' out.txt || { echo "run failed: $(cat err.txt)" >&2; exit 1; }
  cpu=$(grep task-clock perf.txt | cut -d, -f1)
  echo "$(echo "$cpu / 1000" | bc -l) $(echo "$end - $start" | bc -l) $frames $making $threads"
}
echo "# round mode cpu_s wall_s frames cpu_ratio wall_ratio making_s main_cpu_s server_cpu_s (baseline time=$time, $(nproc) cores)"
for r in $(seq "$rounds"); do
  set -- $(run -1)
  c0=$1 w0=$2
  printf '%d none %.3f %.3f 0 1 1\n' "$r" "$c0" "$w0"
  for w in 1 3; do
    set -- $(run $w)
    printf '%d watchers=%d %.3f %.3f %s %.4f %.4f %s %s %s\n' "$r" "$w" "$1" "$2" "$3" \
      "$(echo "$1 / $c0" | bc -l)" "$(echo "$2 / $w0" | bc -l)" "$4" "$5" "$6"
  done
done | tee results.txt
for w in 1 3; do
  awk -v m="watchers=$w" '$2 == m { c[++n] = $6; t[n] = $7; f += $5 / $4
      if ($9 > 0) { mk[n] = $8 / $9; sv[n] = $10 / $3 } }
    function median(a, n,   k, j, x) { for (k = 1; k <= n; k++) for (j = k + 1; j <= n; j++)
      if (a[j] < a[k]) { x = a[k]; a[k] = a[j]; a[j] = x } return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2 }
    END { printf "median over %d rounds, %s: CPU time x%.4f, wall x%.4f (%.1f frames per wall second); making frames %.2f%% of the main thread, server threads %.2f%% of the process\n", n, m, median(c, n), median(t, n), f / n, 100 * median(mk, n), 100 * median(sv, n) }' results.txt
done
cd / && rm -rf "$work"
