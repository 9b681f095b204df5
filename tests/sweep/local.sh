#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# local.sh BILAYER [baseline]: bilayer sweep --on local and bilayer.sweep{...}: any scenario
# can be swept (one without an output= parameter too), the manifest gives each task its seed,
# a rerun skips finished tasks, a sweep with a failed task exits non-zero naming it, and a rerun
# after the fix runs only that task. With `baseline`, also the case of the issue: a
# bilayer.sweep of baseline.lua, which failed at every point ("unknown parameter 'summary'")
# and exited 0.
. "$(dirname "$0")/common.sh"
trap 'rm -rf "$work"' EXIT

cat >any.lua <<LUA
local bad = param("bad", false)
local r = bilayer.sweep{scenario = "bouncing_ball.lua", product = {e_n = {0.5, bad and 7 or 0.9}},
                        dir = "any", args = {"time=0.02"}}
for _, x in ipairs(r) do print(x.stem, x.point.e_n, x.status) end
LUA
"$bilayer" sweep any.lua bad=true >any.out 2>&1 && fail "a sweep with a failed task exited 0"
grep -q "1 of 2 task(s) failed or did not finish: task0001" any.out ||
  fail "the failed task is not named: $(cat any.out)"
[ -e any/task0000.done ] && [ -e any/task0001.failed ] || fail "markers: $(ls any)"
cp any/task0000.done task0000.before
"$bilayer" scenario any.lua bad=true >any2.out 2>&1 && fail "bilayer.sweep with a failed task exited 0"
grep -q "1 sweep task(s) failed: task0001" any2.out || fail "not named: $(cat any2.out)"
cmp -s any/task0000.done task0000.before || fail "a finished task ran again"
# the fixed point is another task (another key): it runs; the finished one does not
"$bilayer" sweep any.lua >any3.out 2>&1 || fail "the fixed sweep failed: $(cat any3.out)"
cmp -s any/task0000.done task0000.before || fail "a finished task ran again after the fix"
grep -q "task0000" any3.out && grep -q "\[1/1\] task0001" any3.out || fail "not only task0001 ran: $(cat any3.out)"
ok "bouncing_ball.lua swept; a failed task exits 1 and is named; reruns skip what is done"

# parameters the scenario would refuse are refused before any task starts, in one line naming
# the scenario's message; before, every task started and failed on them ("unknown parameter")
cat >refused.lua <<LUA
local which = param("which", "seeds")
if which == "seeds" then -- bouncing_ball.lua has no seed parameter
  bilayer.sweep{scenario = "bouncing_ball.lua", product = {e_n = {0.5, 0.9}}, seeds = 2, dir = "rs"}
else -- a misspelt parameter
  bilayer.sweep{scenario = "bouncing_ball.lua", product = {e_m = {0.5, 0.9}}, dir = "rs"}
end
LUA
for which in seeds typo; do
  "$bilayer" scenario refused.lua which=$which >/dev/null 2>err.txt && fail "$which: the sweep ran"
  [ "$(wc -l <err.txt)" = 1 ] && grep -q "refuses the parameters of task task0000" err.txt ||
    fail "$which: $(cat err.txt)"
  [ ! -e rs ] || fail "$which: the refused sweep left its folder: $(ls rs)"
  "$bilayer" sweep refused.lua which=$which --on local >/dev/null 2>err.txt && fail "$which: planned"
  grep -q "refuses the parameters" err.txt || fail "$which, planning: $(cat err.txt)"
done
grep -q "unknown parameter 'e_m'" err.txt || fail "the typo is not named: $(cat err.txt)"
"$bilayer" scenario refused.lua >/dev/null 2>err.txt
grep -q "unknown parameter 'seed'.*seeds= sets the parameter 'seed' of every task" err.txt ||
  fail "no hint for seeds=: $(cat err.txt)"
# args= that name a point's parameter: refused (every task failed: "given twice")
cat >twice.lua <<LUA
bilayer.sweep{scenario = "bouncing_ball.lua", product = {e_n = {0.5, 0.9}}, dir = "tw",
              args = {"e_n=0.7"}}
LUA
"$bilayer" scenario twice.lua >/dev/null 2>err.txt && fail "args twice: the sweep ran"
grep -q "args gives e_n=, which the points set: give it once" err.txt && [ ! -e tw ] ||
  fail "args twice: $(cat err.txt)"
ok "a sweep with parameters its scenario refuses (seeds=, a typo, args= twice) is refused before any task"

# seeds from the task id: task k of a product with 2 seeds runs seed 1 + k % 2
"$bilayer" sweep "$here/study.lua" dir=st time=0.15 >st.out 2>&1 || fail "study: $(tail st.out)"
for k in 0 1 2 3; do
  grep -q "^seed=$((1 + k % 2))$" <(tr -d '"' <"st/task000$k.done" | tr '\\' '\n' | tr -d ' ') ||
    fail "task $k does not run seed $((1 + k % 2))"
done
grep -q "seeds_done" st/results.csv && [ -s st/results.h5 ] && [ -s st/results.md ] ||
  fail "collect wrote no table"
h5dump -a /table/columns st/results.h5 >/dev/null 2>&1 || fail "results.h5 has no /table"
"$bilayer" sweep status st | grep -q "4 done, 0 failed" || fail "status"
ok "seeds from the task id; results.h5, .csv, .md collected"

# a sweep whose binary is removed or relinked under it (a rebuild during a long study) goes on
# with the binary it started with; before, every later task failed to start ("cannot run
# bilayer") and the study aborted
mkdir bin && cp "$bilayer" bin/bilayer
./bin/bilayer sweep "$here/study.lua" dir=rl time=0.15 --jobs 1 >rl.out 2>&1 &
sweep_pid=$!
for _ in $(seq 300); do [ -e rl/task0000.started ] && break; sleep 0.05; done
rm bin/bilayer
wait $sweep_pid || fail "the sweep failed after its binary was removed: $(tail -5 rl.out)"
[ "$(ls rl/task*.done | wc -l)" = 4 ] || fail "not every task finished: $(ls rl)"
ok "a sweep goes on with its own binary when the file is removed under it"

# SIGINT to the sweep process alone (kill, a scheduler; not the terminal's whole group): its
# running tasks get it too and save their checkpoints, the sweep waits for them and exits 130
# saying how to go on, and the rerun resumes them. Before, the sweep ended at "sweep.lua:253:
# interrupted" while its tasks ran on unseen, and a rerun meanwhile failed on their outputs.
"$bilayer" sweep "$here/study.lua" dir=si time=3 >si.out 2>&1 &
sweep_pid=$!
for _ in $(seq 300); do [ -e si/task0001.started ] && break; sleep 0.05; done
sleep 0.5
kill -INT $sweep_pid
wait $sweep_pid
status=$?
[ $status = 130 ] || fail "an interrupted sweep exited $status: $(tail -3 si.out)"
grep -q "sweep interrupted (SIGINT): 2 running task(s) stopped.*run the same command again" si.out ||
  fail "no clear message: $(tail -3 si.out)"
pgrep -f "$work/si/" >/dev/null && fail "tasks of the interrupted sweep still run"
[ -e si/task0000.ck.h5 ] && [ -e si/task0001.ck.h5 ] || fail "no checkpoints: $(ls si)"
"$bilayer" sweep "$here/study.lua" dir=si time=3 >si2.out 2>&1 || fail "the rerun: $(tail -3 si2.out)"
[ "$(grep -c 'resumed from its checkpoint' si2.out)" = 2 ] && [ "$(ls si/task*.done | wc -l)" = 4 ] ||
  fail "the rerun did not resume both: $(cat si2.out)"
ok "SIGINT to the sweep alone stops its tasks at their checkpoints; the rerun resumes them"

# a scenario without output= (bouncing_ball.lua): each task checkpoints to its own
# DIR/STEM.ck.h5 (BILAYER_CHECKPOINT), so a stopped task resumes; before, the tasks shared
# bouncing_ball.ck.h5 in the study's folder and ran again from the start
cat >bb.lua <<LUA
bilayer.sweep{scenario = "bouncing_ball.lua", product = {e_n = {0.5, 0.9}}, dir = "bb",
              args = {"time=150"}}
LUA
"$bilayer" sweep bb.lua >bb.out 2>&1 &
sweep_pid=$!
for _ in $(seq 300); do [ -e bb/task0001.started ] && break; sleep 0.05; done
sleep 1
kill -INT $sweep_pid
wait $sweep_pid
[ -e bb/task0000.ck.h5 ] && [ -e bb/task0001.ck.h5 ] && [ ! -e bouncing_ball.ck.h5 ] ||
  fail "the tasks' checkpoints: $(ls bb .)"
"$bilayer" sweep bb.lua >bb2.out 2>&1 || fail "the rerun: $(tail -3 bb2.out)"
[ "$(grep -c 'resumed from its checkpoint' bb2.out)" = 2 ] || fail "not resumed: $(cat bb2.out)"
"$bilayer" scenario bouncing_ball.lua e_n=0.9 time=150 >bb_continuous.log 2>&1
[ "$(tail -n 1 bb/task0001.log)" = "$(tail -n 1 bb_continuous.log)" ] ||
  fail "the resumed task ends elsewhere: $(tail -n 1 bb/task0001.log) / $(tail -n 1 bb_continuous.log)"
ok "a scenario without output= checkpoints each task to DIR/STEM.ck.h5; stopped tasks resume"

# bad command lines: one line, status 2; a folder that is no sweep: one line, status 1
"$bilayer" sweep any.lua --on moon 2>err.txt >/dev/null
[ $? = 2 ] && [ "$(wc -l <err.txt)" = 1 ] && grep -q "local, slurm or parallel" err.txt ||
  fail "--on moon: $(cat err.txt)"
"$bilayer" sweep any.lua --jobs 0 2>err.txt >/dev/null
[ $? = 2 ] && grep -q "integer >= 1" err.txt || fail "--jobs 0: $(cat err.txt)"
"$bilayer" sweep status nowhere 2>err.txt
[ $? = 1 ] && [ "$(wc -l <err.txt)" = 1 ] && grep -q "no folder 'nowhere'" err.txt ||
  fail "status of no folder: $(cat err.txt)"
mkdir -p empty
"$bilayer" sweep status empty 2>err.txt
[ $? = 1 ] && [ "$(wc -l <err.txt)" = 1 ] && grep -q "empty' holds no study.lua" err.txt ||
  fail "status of no sweep: $(cat err.txt)"
"$bilayer" sweep task st 9 2>err.txt
[ $? = 1 ] && grep -q "no array task 9" err.txt || fail "task 9: $(cat err.txt)"
ok "bad sweep command lines and folders: one line each, status 2 or 1"

if [ "$2" = baseline ]; then
  cat >base.lua <<LUA
local r = bilayer.sweep{scenario = "baseline.lua", points = {{coverage = 0.2}}, dir = "base",
                        args = {"time=0.05", "transient=0.02"}}
assert(r[1].summary and r[1].summary.light.F_h == r[1].summary.light.F_h, "no F in the summary")
print("F =", r[1].summary.light.F_h)
LUA
  "$bilayer" scenario base.lua >base.out 2>&1 || fail "bilayer.sweep of baseline.lua: $(cat base.out)"
  ok "bilayer.sweep{scenario = \"baseline.lua\"}: $(grep 'F =' base.out)"
  # paper/all.lua through the sweep: its report pass runs nothing, so rebuild.md gives each
  # scenario's task-seconds from the markers (it held the report pass's 0-2 s wall times)
  "$bilayer" sweep paper/all.lua short=true only=glued,friction dir=pa figures=pf >pa.out 2>&1 ||
    fail "sweep paper/all.lua: $(tail -5 pa.out)"
  grep -q "^| glued | 2 of 2 | [0-9]* |$" pf/rebuild.md && grep -q "^| all | 4 | [1-9][0-9]* |$" pf/rebuild.md ||
    fail "rebuild.md after the sweep: $(cat pf/rebuild.md)"
  ok "bilayer sweep paper/all.lua: rebuild.md holds the tasks' seconds"
fi
