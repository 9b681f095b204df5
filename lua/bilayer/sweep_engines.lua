-- SPDX-License-Identifier: GPL-3.0-or-later
-- sweep_engines.lua: a study (the tasks of one or more sweeps, DIR/study.lua) handed to an
-- engine: local processes, a Slurm job array (sbatch, the task from SLURM_ARRAY_TASK_ID) or
-- GNU parallel (joblog, --resume-failed, ssh hosts); the task runner those engines start
-- (`bilayer sweep task`); and the status of a study from its markers and from squeue/sacct.
local bilayer = ...
local q = function(s) return bilayer._shell_quote(s) end

local function write_file(path, text)
  local f = assert(io.open(path, "w"))
  f:write(text)
  f:close()
end

--- bilayer._study(dir, sweep_dirs, per_task): the study of these sweeps (their manifests),
--- written to DIR/study.lua: every task once, numbered 0..N-1 in the sweeps' order; array
--- task i of an engine runs tasks i * per_task ... (i + 1) * per_task - 1.
function bilayer._study(dir, sweep_dirs, per_task)
  local study = {dir = dir, sweeps = sweep_dirs, per_task = per_task or 1, tasks = {},
                 executable = bilayer.executable(), version = bilayer.version,
                 cwd = bilayer._cwd()} -- the tasks run there, where their relative paths point
  for _, d in ipairs(sweep_dirs) do
    local m = bilayer.load_table(d .. "/manifest.lua")
      or bilayer.raise("sweep: no manifest in " .. d)
    if m.jobs and m.jobs > (study.jobs or 0) then study.jobs = m.jobs end -- the sweeps' jobs=
    for _, t in ipairs(m.tasks) do
      study.tasks[#study.tasks + 1] = {id = #study.tasks, prefix = t.prefix, key = t.key, args = t.args,
                                       stem = t.stem, cost = t.cost}
    end
  end
  bilayer.mkdir(dir)
  bilayer.save_table(dir .. "/study.lua", study)
  return study
end

--- The study of DIR: its study.lua, or one made from DIR/manifest.lua (a sweep run by a
--- script); an error naming DIR when it has neither.
function bilayer._load_study(dir)
  local s = bilayer.load_table(dir .. "/study.lua")
  if s then return s end
  if bilayer._readable(dir .. "/manifest.lua") then
    return bilayer._study(dir, {bilayer._absolute(dir)}, 1)
  end
  if not bilayer._readable(dir .. "/.") then -- (a folder opens for reading on Linux)
    bilayer.raise("sweep: no folder '" .. dir .. "' (give the dir= of a sweep, where its " ..
                  "study.lua or manifest.lua is)")
  end
  bilayer.raise("sweep: '" .. dir .. "' holds no study.lua or manifest.lua (not a sweep folder)")
end

local function bundles(study)
  return (#study.tasks + study.per_task - 1) // study.per_task
end

local function bundle_tasks(study, i)
  local out = {}
  for g = i * study.per_task, math.min((i + 1) * study.per_task, #study.tasks) - 1 do
    out[#out + 1] = study.tasks[g + 1]
  end
  return out
end

-- the array tasks that still have a task not done
local function unfinished(study)
  local out = {}
  for i = 0, bundles(study) - 1 do
    for _, t in ipairs(bundle_tasks(study, i)) do
      if bilayer._task_state(t) ~= "done" then out[#out + 1] = i; break end
    end
  end
  return out
end

-- "0-3,7,9-10": the compact list sbatch --array takes
local function ranges(list)
  local parts, k = {}, 1
  while k <= #list do
    local j = k
    while j < #list and list[j + 1] == list[j] + 1 do j = j + 1 end
    parts[#parts + 1] = j > k and (list[k] .. "-" .. list[j]) or tostring(list[k])
    k = j + 1
  end
  return table.concat(parts, ",")
end

--- `bilayer sweep task DIR [I ...]`: runs array tasks I of the study (default: the one
--- SLURM_ARRAY_TASK_ID names), their tasks one after the other; 0 when all are done.
function bilayer._sweep_task(dir, indices)
  local study = bilayer._load_study(dir)
  if #indices == 0 then
    local env = os.getenv("SLURM_ARRAY_TASK_ID")
    indices = {tonumber(env) or bilayer.raise("sweep task: no task given and " ..
                                              "SLURM_ARRAY_TASK_ID is not set")}
  end
  local tasks = {}
  for _, i in ipairs(indices) do
    if math.tointeger(i) == nil or i < 0 or i >= bundles(study) then
      bilayer.raise(string.format("sweep task: no array task %s in %s (0 to %d)",
                                  tostring(i), dir, bundles(study) - 1))
    end
    for _, t in ipairs(bundle_tasks(study, i)) do tasks[#tasks + 1] = t end
  end
  local _, failed = bilayer._run_tasks(tasks, 1)
  return #failed == 0 and 0 or 1
end

--- Local processes: --jobs tasks at a time (else the largest jobs= of the sweeps, else 2),
--- the costliest first.
function bilayer._engine_local(study, o)
  local order = {}
  for k, t in ipairs(study.tasks) do order[k] = t end
  table.sort(order, function(a, b) -- stable: the costliest first, else the study's order
    local ca, cb = a.cost or 0, b.cost or 0
    if ca ~= cb then return ca > cb end
    return a.prefix < b.prefix
  end)
  local _, failed = bilayer._run_tasks(order, o.jobs or study.jobs or 2)
  return failed
end

local function run_capture(cmd)
  local p = io.popen(cmd .. " 2>&1")
  local text = p:read("a")
  local ok, _, code = p:close()
  return ok, text, code
end

--- Slurm: the job script DIR/slurm/job.sh and an array of the array tasks not done
--- (`%throttle` at a time), extra sbatch options passed through; returns the job id.
function bilayer._engine_slurm(study, o)
  local dir = study.dir
  local pending = unfinished(study)
  if #pending == 0 then print("bilayer sweep: every task is done; nothing submitted"); return nil end
  bilayer.mkdir(dir .. "/slurm")
  local script = dir .. "/slurm/job.sh"
  write_file(script, table.concat({
    "#!/bin/sh",
    "# written by bilayer sweep: array task $SLURM_ARRAY_TASK_ID runs its " .. study.per_task ..
    " task(s) of " .. dir .. "/study.lua",
    "exec " .. q(study.executable) .. " sweep task " .. q(dir), ""}, "\n"))
  local array = ranges(pending) .. (o.throttle and ("%" .. o.throttle) or "")
  local cmd = {"sbatch", "--parsable", "--array=" .. array, "--job-name=bilayer-sweep",
               "--output=" .. dir .. "/slurm/%A_%a.out", "--chdir=" .. (study.cwd or dir)}
  for _, a in ipairs(o.sbatch or {}) do cmd[#cmd + 1] = a end
  cmd[#cmd + 1] = script
  local quoted = {}
  for k, a in ipairs(cmd) do quoted[k] = q(a) end
  local ok, text, code = run_capture(table.concat(quoted, " "))
  local id = ok and text:match("^(%d+)")
  if not id then
    bilayer.raise(string.format("sweep: sbatch failed (status %s): %s", tostring(code),
                                (text:gsub("%s+$", ""))))
  end
  local jobs = bilayer.load_table(dir .. "/slurm/jobs.lua") or {}
  jobs[#jobs + 1] = {id = id, array = pending, time = os.time()}
  bilayer.save_table(dir .. "/slurm/jobs.lua", jobs)
  print(string.format("submitted job %s: array %s (%d array task(s) of %d task(s) each, %d " ..
                      "task(s) in all); see `bilayer sweep status %s`", id, array, #pending,
                      study.per_task, #study.tasks, dir))
  return id
end

--- GNU parallel: one job per array task not done, `--joblog DIR/parallel.joblog
--- --resume-failed`, `-j jobs`, `-S hosts` (ssh logins, `:` this host), extra options passed.
function bilayer._engine_parallel(study, o)
  local dir = study.dir
  local cmd = {"parallel", "--joblog", dir .. "/parallel.joblog", "--resume-failed",
               "-j", tostring(o.jobs or study.jobs or 2)}
  if o.hosts then cmd[#cmd + 1] = "-S"; cmd[#cmd + 1] = o.hosts end
  if o.hosts or o.sshloginfile then -- on other hosts too, the tasks run in this folder
    cmd[#cmd + 1] = "--workdir"; cmd[#cmd + 1] = study.cwd or dir
  end
  if o.sshloginfile then cmd[#cmd + 1] = "--sshloginfile"; cmd[#cmd + 1] = o.sshloginfile end
  for _, a in ipairs(o.parallel or {}) do cmd[#cmd + 1] = a end
  for _, a in ipairs{study.executable, "sweep", "task", dir, ":::"} do cmd[#cmd + 1] = a end
  -- every array task is listed, so that --resume-failed finds the same command lines as
  -- before; those done return at once (their markers)
  for i = 0, bundles(study) - 1 do cmd[#cmd + 1] = tostring(i) end
  local quoted = {}
  for k, a in ipairs(cmd) do quoted[k] = q(a) end
  local ok, _, code = os.execute(table.concat(quoted, " "))
  if not ok and code == 127 then bilayer.raise("sweep: GNU parallel is not installed") end
  local failed = {}
  for _, t in ipairs(study.tasks) do
    if bilayer._task_state(t) ~= "done" then failed[#failed + 1] = t end
  end
  return failed
end

-- array task -> state of the newest Slurm job that ran it ("RUNNING", "PENDING", ...)
local function slurm_states(dir)
  local jobs = bilayer.load_table(dir .. "/slurm/jobs.lua")
  if not jobs then return nil end
  local states, ids = {}, {}
  for _, j in ipairs(jobs) do ids[#ids + 1] = j.id end
  local function read(cmd, pattern)
    local ok, text = run_capture(cmd)
    if not ok then return false end
    for job, idx, state in text:gmatch(pattern) do
      states[tonumber(idx)] = {job = job, state = state}
    end
    return true
  end
  -- sacct first (finished and cancelled too, where accounting is kept), then squeue (live)
  local has_sacct = read("sacct -n -P -X -o JobID,State -j " .. table.concat(ids, ","),
                         "(%d+)_(%d+)|(%u+)")
  local has_squeue = read("squeue -h -r -o '%i %T' -j " .. table.concat(ids, ","),
                          "(%d+)_(%d+) (%u+)")
  return states, has_sacct, has_squeue
end

--- `bilayer sweep status DIR`: the count of tasks pending, running, done and failed, from the
--- markers and, for a study sent to Slurm, from squeue and sacct where they answer; a line
--- for every task not done. Returns the counts.
function bilayer.sweep_status(dir, o)
  local study = bilayer._load_study(dir)
  local slurm, has_sacct, has_squeue = slurm_states(study.dir)
  local counts = {pending = 0, running = 0, done = 0, failed = 0}
  local lines = {}
  for g, t in ipairs(study.tasks) do
    local state, marker = bilayer._task_state(t)
    local bundle = (g - 1) // study.per_task
    local s = slurm and slurm[bundle]
    local shown = state
    if state == "started" then
      -- a started task whose scheduler says it has ended (or, on this host, whose process is
      -- gone) was killed: it resumes when rerun
      local live
      if s then live = s.state == "RUNNING" or s.state == "COMPLETING"
      elseif slurm and has_squeue then live = false
      elseif marker.host == bilayer._hostname() then live = bilayer._readable("/proc/" .. marker.pid .. "/stat")
      else live = true end
      shown = live and "running" or "failed"
    elseif state == "pending" and s and s.state == "RUNNING" then
      shown = "running"
    end
    counts[shown == "failed" and "failed" or shown] = counts[shown] + 1
    if shown ~= "done" or (o and o.all) then
      local detail = marker and marker.host and string.format(" on %s, attempt %d", marker.host,
                                                               marker.attempts or 1) or ""
      if state == "failed" then detail = detail .. string.format(", status %d", marker.status) end
      if bilayer._readable(bilayer._task_files(t.prefix).checkpoint) then
        detail = detail .. ", checkpoint kept (a rerun resumes it)"
      end
      lines[#lines + 1] = string.format("  %-24s %-8s%s%s", t.stem, shown, detail,
                                        s and string.format(" [slurm %s_%d: %s]", s.job, bundle,
                                                            s.state) or "")
    end
  end
  print(string.format("%s: %d task(s): %d pending, %d running, %d done, %d failed%s", study.dir,
                      #study.tasks, counts.pending, counts.running, counts.done, counts.failed,
                      slurm and string.format(" (slurm: %s%s)", has_squeue and "squeue" or
                                              "no squeue", has_sacct and ", sacct" or ", no sacct")
                      or ""))
  for _, l in ipairs(lines) do print(l) end
  return counts
end
