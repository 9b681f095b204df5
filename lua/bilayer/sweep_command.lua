-- SPDX-License-Identifier: GPL-3.0-or-later
-- sweep_command.lua: `bilayer sweep`: plans a study (its file run with BILAYER_SWEEP_PLAN set,
-- so that every bilayer.sweep in it, in any process it starts, lists its tasks instead of
-- running them), hands it to an engine, and once every task is done runs the file again for
-- its own tables and figures and collects each sweep; `status`, `collect` and `task` on a
-- sweep folder.
local bilayer = ...

local usage = [[
usage: bilayer sweep SWEEP.lua [--on local|slurm|parallel] [options] [name=value ...]
       bilayer sweep status DIR [--all]     tasks pending, running, done, failed (markers, squeue, sacct)
       bilayer sweep collect DIR            DIR/results.h5, .csv, .md and the F, T_g figures
       bilayer sweep task DIR [I ...]       run array tasks I (default $SLURM_ARRAY_TASK_ID)
SWEEP.lua calls bilayer.sweep{scenario=, points= or product=, seeds=, dir=, ...} (any script
that does, paper/all.lua included); name=value pairs are its parameters.
options:
  --on ENGINE        local (default): --jobs tasks at a time; slurm: a job array (sbatch),
                     returns at once; parallel: GNU parallel (joblog, --resume-failed)
  --jobs N           tasks at a time, local and parallel (default: the sweeps' jobs=, else 2)
  --dir DIR          the study folder (default: the sweep's dir, or the folder above several)
  --per-task N       tasks per array task / parallel job, for short tasks (default 1)
  --throttle K       slurm: at most K array tasks at once (--array=...%K)
  --sbatch OPT       slurm: an sbatch option, passed through (repeat it: --sbatch=--time=2:00:00)
  --hosts LIST       parallel: -S LIST (ssh logins; ':' is this host)
  --sshloginfile F   parallel: --sshloginfile F
  --parallel OPT     parallel: an option passed through (repeat it)
A rerun skips the tasks done, reruns the failed ones, and resumes the killed ones from their
checkpoint. Exit status: 0 every task done (or, slurm, submitted), 1 a task failed or an
error, 2 usage.]]

local function parse(argv)
  local o = {on = "local", params = {}, sbatch = {}, parallel = {}}
  local value_of = {["--on"] = "on", ["--jobs"] = "jobs", ["--dir"] = "dir",
                    ["--per-task"] = "per_task", ["--throttle"] = "throttle",
                    ["--hosts"] = "hosts", ["--sshloginfile"] = "sshloginfile"}
  local lists = {["--sbatch"] = "sbatch", ["--parallel"] = "parallel"}
  local numeric = {jobs = true, per_task = true, throttle = true}
  local k = 1
  while k <= #argv do
    local a = argv[k]
    local name, inline = a:match("^(%-%-[%w-]+)=(.*)$")
    name = name or a
    local key = value_of[name] or lists[name]
    if key then
      local v = inline
      if not v then k = k + 1; v = argv[k] end
      if not v then return nil, name .. " needs a value" end
      if lists[name] then
        o[key][#o[key] + 1] = v
      elseif numeric[key] then
        o[key] = math.tointeger(tonumber(v))
        if not o[key] or o[key] < 1 then return nil, name .. " needs an integer >= 1" end
      else
        o[key] = v
      end
    elseif a:sub(1, 1) == "-" then
      return nil, "unknown option " .. a
    elseif a:find("=", 1, true) then
      o.params[#o.params + 1] = a
    elseif not o.file then
      o.file = a
    else
      return nil, "one sweep file expected (got '" .. o.file .. "' and '" .. a .. "')"
    end
    k = k + 1
  end
  if not o.file then return nil, "no sweep file given" end
  if o.on ~= "local" and o.on ~= "slurm" and o.on ~= "parallel" then
    return nil, "--on must be local, slurm or parallel (got '" .. o.on .. "')"
  end
  return o
end

-- the deepest folder holding every sweep folder
local function common_parent(dirs)
  local common
  for _, d in ipairs(dirs) do
    local parts = {}
    for p in d:gmatch("[^/]+") do parts[#parts + 1] = p end
    if not common then
      common = parts
    else
      local n = 0
      while n < #common and n < #parts and common[n + 1] == parts[n + 1] do n = n + 1 end
      for i = #common, n + 1, -1 do common[i] = nil end
    end
  end
  if #dirs == 1 then return dirs[1] end
  return "/" .. table.concat(common, "/")
end

-- runs the sweep file; planning: every bilayer.sweep lists its folder in the plan file
local function run_file(o, plan)
  local args = {"scenario", o.file}
  for _, p in ipairs(o.params) do args[#args + 1] = p end
  bilayer.spawn(args, {env = {BILAYER_SWEEP_PLAN = plan or ""}})
  local _, status = bilayer.wait()
  return status
end

local function plan_study(o)
  local plan = os.tmpname()
  os.remove(plan)
  local status = run_file(o, plan)
  local list = bilayer.load_table(plan) or {}
  os.remove(plan)
  if status ~= 0 then
    bilayer.raise(string.format("sweep: planning %s failed (status %d)", o.file, status))
  end
  local dirs, seen = {}, {}
  for _, d in ipairs(list) do
    if not seen[d] then seen[d] = true; dirs[#dirs + 1] = d end
  end
  if #dirs == 0 then
    bilayer.raise("sweep: " .. o.file .. " ran no bilayer.sweep{...}: nothing to run")
  end
  local dir = o.dir and bilayer._absolute(o.dir) or common_parent(dirs)
  return bilayer._study(dir, dirs, o.per_task or 1)
end

local function run_study(o)
  local study = plan_study(o)
  print(string.format("bilayer sweep: %d task(s) in %d sweep(s), study %s/study.lua, on %s",
                      #study.tasks, #study.sweeps, study.dir, o.on))
  if o.on == "slurm" then
    bilayer._engine_slurm(study, o)
    return 0
  end
  local t0 = bilayer.clock()
  local failed = o.on == "parallel" and bilayer._engine_parallel(study, o)
                 or bilayer._engine_local(study, o)
  if #failed > 0 then
    local names = {}
    for _, t in ipairs(failed) do names[#names + 1] = t.stem end
    io.stderr:write(string.format("bilayer sweep: %d of %d task(s) failed or did not finish: " ..
                                  "%s (their logs: DIR/STEM.log; rerun to retry them)\n", #failed,
                                  #study.tasks, table.concat(names, ", ")))
    return 1
  end
  print(string.format("bilayer sweep: every task done (%.1f s); finishing %s", bilayer.clock() - t0,
                      o.file))
  if run_file(o, nil) ~= 0 then return 1 end
  for _, d in ipairs(study.sweeps) do bilayer.sweep_collect(d) end
  return 0
end

function bilayer._sweep_command(...)
  local argv = {...}
  local sub = argv[1]
  if sub == nil then io.stderr:write(usage, "\n"); return 2 end
  if sub == "--help" or sub == "-h" then print(usage); return 0 end
  if sub == "status" or sub == "collect" then
    local dir = argv[2]
    if not dir or (argv[3] and not (sub == "status" and argv[3] == "--all")) or argv[4] then
      io.stderr:write("usage: bilayer sweep " .. sub .. " DIR" .. (sub == "status" and " [--all]" or "") .. "\n")
      return 2
    end
    if sub == "status" then
      local c = bilayer.sweep_status(dir, {all = argv[3] == "--all"})
      return c.failed > 0 and 1 or 0
    end
    local study = bilayer._load_study(dir)
    for _, d in ipairs(study.sweeps) do bilayer.sweep_collect(d) end
    return 0
  end
  if sub == "task" then
    if not argv[2] then io.stderr:write("usage: bilayer sweep task DIR [I ...]\n"); return 2 end
    local ids = {}
    for k = 3, #argv do
      ids[#ids + 1] = math.tointeger(tonumber(argv[k])) or
                      bilayer.raise("sweep task: '" .. argv[k] .. "' is not a task number")
    end
    return bilayer._sweep_task(argv[2], ids)
  end
  local o, err = parse(argv)
  if not o then io.stderr:write("bilayer sweep: ", err, " (bilayer sweep --help)\n"); return 2 end
  return run_study(o)
end
