#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# parallel.sh BILAYER: bilayer sweep --on parallel with GNU parallel on this host (-S 2/:, a
# joblog): the 4 summaries equal the local run's bit for bit; then a study whose running task
# is killed (SIGTERM, as parallel and Slurm stop jobs) fails, and a rerun (--resume-failed on
# the joblog) runs only that task again, resumed from its checkpoint.
. "$(dirname "$0")/common.sh"
trap 'rm -rf "$work"' EXIT
command -v parallel >/dev/null || fail "GNU parallel is not installed (apt-get install -y parallel)"

local_reference
"$bilayer" sweep "$here/study.lua" dir=par --on parallel --hosts 2/: >par.out 2>&1 ||
  fail "the parallel study failed: $(tail -n 5 par.out)"
[ "$(($(wc -l <par/parallel.joblog) - 1))" = 4 ] || fail "the joblog has not 4 jobs: $(cat par/parallel.joblog)"
same_summaries par local

# time=8: seconds of wall time even on a quiet machine, so that the kill 1.5 s after the start
# finds the task running
"$bilayer" sweep "$here/study.lua" dir=kill time=8 --on parallel >kill.out 2>&1 &
sweep=$!
prefix=$(running_task kill) || exit 1
pid=$(field "$prefix.started" pid)
kill -TERM "$pid" || fail "no process $pid for $prefix"
wait $sweep && fail "the study with a killed task exited 0"
grep -q "1 of 4 task(s) failed" kill.out || fail "the failure is not reported: $(tail -n 3 kill.out)"
[ -s "$prefix.ck.h5" ] || fail "the killed task left no checkpoint"
"$bilayer" sweep status kill | grep -q "3 done, 1 failed" || fail "status: not 3 done and 1 failed"
for f in kill/task*.done; do cp "$f" "$f.before"; done
"$bilayer" sweep "$here/study.lua" dir=kill time=8 --on parallel >kill2.out 2>&1 ||
  fail "the rerun failed: $(tail -n 5 kill2.out)"
[ "$(($(wc -l <kill/parallel.joblog) - 1))" = 5 ] ||
  fail "the joblog should hold 4 jobs and 1 rerun: $(cat kill/parallel.joblog)"
for f in kill/task*.done.before; do
  cmp -s "$f" "${f%.before}" || fail "${f%.before} was rewritten: a finished task ran again"
done
[ "$(field "$prefix.done" resumed)" = true ] || fail "$prefix did not resume"
step=$(sed -n 's/.*resuming .* (step \([0-9]*\)).*/\1/p' "$prefix.log")
[ -n "$step" ] && [ "$step" -gt 0 ] || fail "$prefix.log says no resume from a step > 0"
continuous_summary "$(pwd)/$prefix" continuous.summary.lua
cmp -s continuous.summary.lua "$prefix.summary.lua" ||
  fail "the resumed task's summary differs from a continuous run's"
ok "task $prefix killed, rerun with --resume-failed: only it ran again, resumed from step $step, summary equal to a continuous run's"
