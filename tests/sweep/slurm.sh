#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# slurm.sh BILAYER: bilayer sweep on a real Slurm: a one-node cluster of this host started here
# (slurm_cluster.sh), an array of 4 tasks submitted, waited for and collected, its summaries
# equal to the local run's bit for bit; then a study whose running task is cancelled with
# scancel, resubmitted: only that task runs again, and it resumes from its checkpoint (its
# summary equal to a continuous run's). Every daemon is stopped by its pid; a cluster that
# does not start fails the test.
. "$(dirname "$0")/common.sh"
. "$here/slurm_cluster.sh"
trap 'stop_cluster; rm -rf "$work"' EXIT
start_cluster "$work/cluster" || fail "the Slurm daemons did not start (above)"
ok "slurmctld, slurmd and munged up: $(sinfo -h -o '%N %T %c CPUs')"

wait_jobs() { # until squeue lists none of the study's jobs, at most $1 s
  for _ in $(seq $(($1 * 5))); do
    [ -z "$(squeue -h -o %i)" ] && return 0
    sleep 0.2
  done
  fail "jobs still queued after $1 s: $(squeue)"
}
job_id() { sed -n 's/^submitted job \([0-9]*\).*/\1/p' "$1"; }

local_reference
"$bilayer" sweep "$here/study.lua" dir=slurm --on slurm --throttle 2 >submit.out 2>&1 ||
  fail "submitting: $(cat submit.out)"
cat submit.out
job=$(job_id submit.out)
[ -n "$job" ] || fail "no job id printed"
grep -q "array 0-3%2" submit.out || fail "not an array 0-3%2: $(cat submit.out)"
wait_jobs 60
"$bilayer" sweep status slurm | tee status.out
grep -q "4 done, 0 failed" status.out || fail "not 4 done"
"$bilayer" sweep collect slurm >/dev/null || fail "collect slurm"
"$bilayer" sweep collect local >/dev/null || fail "collect local"
same_summaries slurm local
[ -s slurm/results.h5 ] && [ -s slurm/flatness.png ] || fail "no results.h5 or figure"

# a task cancelled while it runs, resubmitted: time=8 (seconds of wall time even on a quiet
# machine, so that the cancel 1.5 s after its start finds it running), two at a time
"$bilayer" sweep "$here/study.lua" dir=cancel time=8 --on slurm >submit2.out 2>&1 ||
  fail "submitting: $(cat submit2.out)"
job=$(job_id submit2.out)
prefix=$(running_task cancel) || exit 1
index=$((10#${prefix##*task}))
scancel "${job}_$index" || fail "scancel ${job}_$index"
wait_jobs 60
"$bilayer" sweep status cancel | tee status2.out
grep -q "3 done, 1 failed" status2.out || fail "after scancel: not 3 done and 1 failed"
[ -s "$prefix.ck.h5" ] || fail "the cancelled task left no checkpoint"
[ -e "$prefix.done" ] && fail "the cancelled task has a done marker"
for f in cancel/task*.done; do cp "$f" "$f.before"; done
"$bilayer" sweep "$here/study.lua" dir=cancel time=8 --on slurm >submit3.out 2>&1 ||
  fail "resubmitting: $(cat submit3.out)"
cat submit3.out
grep -q "array $index (1 array task" submit3.out || fail "the resubmission is not array $index alone"
wait_jobs 60
"$bilayer" sweep status cancel | tee status3.out
grep -q "4 done, 0 failed" status3.out || fail "after the resubmission: not 4 done"
for f in cancel/task*.done.before; do
  cmp -s "$f" "${f%.before}" || fail "${f%.before} was rewritten: a finished task ran again"
done
[ "$(field "$prefix.done" resumed)" = true ] || fail "$prefix did not resume"
[ "$(field "$prefix.done" attempts)" = 2 ] || fail "$prefix: not 2 attempts"
step=$(sed -n 's/.*resuming .* (step \([0-9]*\)).*/\1/p' "$prefix.log")
[ -n "$step" ] && [ "$step" -gt 0 ] || fail "$prefix.log says no resume from a step > 0"
continuous_summary "$(pwd)/$prefix" continuous.summary.lua
cmp -s continuous.summary.lua "$prefix.summary.lua" ||
  fail "the resumed task's summary differs from a continuous run's"
ok "scancel of task $index, resubmitted: only it ran again, resumed from step $step of its checkpoint, summary equal to a continuous run's"
