-- SPDX-License-Identifier: GPL-3.0-or-later
-- sweep.lua: a sweep as tasks on disk: the manifest (task id, parameters, seed), each task's
-- output, log, summary and markers (started, done last, failed), the task runner that skips
-- finished tasks and resumes interrupted ones from their checkpoint, the local engine (`jobs`
-- processes at a time) and bilayer.sweep{...}. The cluster engines are sweep_engines.lua, the
-- results table sweep_collect.lua, the command sweep_command.lua.
local bilayer = ...

local function serialize(v, indent, out)
  local t = type(v)
  if t == "number" then
    if v ~= v then out[#out + 1] = "0/0"
    elseif v == math.huge then out[#out + 1] = "math.huge"
    elseif v == -math.huge then out[#out + 1] = "-math.huge"
    elseif math.type(v) == "integer" then out[#out + 1] = tostring(v)
    else out[#out + 1] = string.format("%.17g", v) end
  elseif t == "string" then out[#out + 1] = string.format("%q", v)
  elseif t == "boolean" then out[#out + 1] = tostring(v)
  elseif t == "table" then
    out[#out + 1] = "{"
    local n = #v
    for i = 1, n do serialize(v[i], indent, out); out[#out + 1] = "," end
    local keys = {}
    for k in pairs(v) do
      if type(k) == "string" then keys[#keys + 1] = k end
    end
    table.sort(keys)
    for _, k in ipairs(keys) do
      out[#out + 1] = "\n" .. indent .. string.format("[%q]=", k)
      serialize(v[k], indent .. " ", out)
      out[#out + 1] = ","
    end
    out[#out + 1] = "}"
  else
    out[#out + 1] = "nil"  -- functions, userdata: not data
  end
end

--- bilayer.save_table(path, t): writes a table of numbers, strings, booleans and tables as a Lua
--- file that `dofile(path)` returns (written aside and renamed: never half written).
function bilayer.save_table(path, t)
  local out = {"return "}
  serialize(t, " ", out)
  local f = assert(io.open(path .. ".tmp", "w"))
  f:write(table.concat(out), "\n")
  f:close()
  assert(os.rename(path .. ".tmp", path))
end

local function quiet_mkdir(dir)
  os.execute("mkdir -p '" .. dir:gsub("'", "'\\''") .. "'")
end
bilayer.mkdir = quiet_mkdir


local function readable(path)
  local f = io.open(path)
  if f then f:close() end
  return f ~= nil
end
bilayer._readable = readable

--- bilayer.load_table(path): the table a file written by save_table holds, nil when it is
--- missing or unreadable (a marker half written by a killed process is not a marker).
function bilayer.load_table(path)
  if not readable(path) then return nil end
  local chunk = loadfile(path, "t", {math = {huge = math.huge}})
  if not chunk then return nil end
  local ok, t = pcall(chunk)
  return ok and type(t) == "table" and t or nil
end

local function shell_quote(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end
bilayer._shell_quote = shell_quote

-- the current folder, as the tasks on other nodes will find it (a shared file system)
local function cwd()
  local p = io.popen("pwd -P")
  local here = p:read("l")
  p:close()
  return here
end
bilayer._cwd = cwd

local function absolute(path)
  if path:sub(1, 1) == "/" then return path end
  return ((cwd() .. "/" .. path):gsub("/%./", "/"))
end
bilayer._absolute = absolute

-- FNV-1a of a text: a task's key changes when its scenario's text does
local function checksum(text)
  local h = 0x811c9dc5
  for i = 1, #text do h = ((h ~ text:byte(i)) * 0x01000193) & 0xffffffff end
  return string.format("%08x", h)
end

local function read_all(path)
  local f = io.open(path, "rb")
  if not f then return nil end
  local t = f:read("a")
  f:close()
  return t
end
bilayer._read_all = read_all

local function hostname()
  return ((read_all("/proc/sys/kernel/hostname") or "?"):gsub("%s+$", ""))
end
bilayer._hostname = hostname

-- the scenario's path as the bilayer command resolves it: a file here, else a shipped one
local function resolve_scenario(name)
  if readable(name) then return absolute(name) end
  local shipped = bilayer._scenario_dir and (bilayer._scenario_dir .. "/" .. name)
  if shipped and readable(shipped) then return absolute(shipped) end
  bilayer.raise("bilayer.sweep: scenario '" .. name .. "' is neither a file here nor a shipped scenario")
end

--- The files of a task, from its prefix (DIR/STEM): output, log, summary, checkpoint, markers.
function bilayer._task_files(prefix)
  return {output = prefix .. ".h5", log = prefix .. ".log", summary = prefix .. ".summary.lua",
          checkpoint = prefix .. ".ck.h5", started = prefix .. ".started",
          done = prefix .. ".done", failed = prefix .. ".failed"}
end

--- The summaries the tasks of a finished sweep left in DIR (the report modes of the paper
--- scenarios rebuild their tables from them, running nothing): for each point, in order,
--- {point=, summary=, status=}, summary nil and status "no summary" where a task left none.
function bilayer._saved_summaries(dir, points, stem)
  local out = {}
  for k, p in ipairs(points) do
    local s = bilayer.load_table(bilayer._task_files(dir .. "/" .. stem(p)).summary)
    out[k] = {point = p, summary = s, status = s and 0 or "no summary"}
  end
  return out
end

--- The state of a task from its markers: "done" (its done marker, for this very task: same
--- key), "failed", "started" (running, or killed: no end marker) or "pending"; and the marker.
function bilayer._task_state(task)
  local f = bilayer._task_files(task.prefix)
  local done = bilayer.load_table(f.done)
  if done and done.key == task.key then return "done", done end
  local failed = bilayer.load_table(f.failed)
  if failed and failed.key == task.key then return "failed", failed end
  local started = bilayer.load_table(f.started)
  if started and started.key == task.key then return "started", started end
  return "pending"
end

-- the process of a task: the scenario with its parameters, or its resume when a checkpoint of
-- this very task exists (a started marker with its key: the checkpoint is not another's)
local function task_command(task, f)
  local state, marker = bilayer._task_state(task)
  if (state == "started" or state == "failed") and readable(f.checkpoint) then
    return {"resume", f.checkpoint}, marker.attempts or 1
  end
  os.remove(f.checkpoint)
  return task.args, state == "pending" and 0 or (marker.attempts or 1)
end

-- starts a task; returns its pid and what finish_task needs
local function start_task(task)
  local f = bilayer._task_files(task.prefix)
  local args, attempts = task_command(task, f)
  os.remove(f.summary)
  local run = {task = task, files = f, resumed = args[1] == "resume", started = bilayer.clock(),
               attempts = attempts + 1}
  local ok, pid = pcall(bilayer.spawn, args, {log = f.log, append = run.resumed,
                                              env = {BILAYER_SUMMARY = f.summary,
                                                     BILAYER_CHECKPOINT = f.checkpoint}})
  if not ok then -- the task fails, the sweep goes on with the others
    run.error = tostring(pid):gsub("^[^:]*:%d+: ", "")
    return run
  end
  run.pid = pid
  bilayer.save_table(f.started, {key = task.key, host = hostname(), pid = run.pid,
                                 attempts = run.attempts, time = os.time(),
                                 resumed = run.resumed})
  return run
end

local function log_tail(path, n)
  local text = read_all(path) or ""
  return text:sub(-(n or 400))
end

-- the markers of an ended task: done (written last, after its summary) or failed
local function finish_task(run, status)
  local f, task = run.files, run.task
  local wall = bilayer.clock() - run.started
  local summary = status == 0 and bilayer.load_table(f.summary) or nil
  local marker = {key = task.key, id = task.id, status = status, wall = wall, host = hostname(),
                  attempts = run.attempts, resumed = run.resumed, time = os.time()}
  if summary then
    os.remove(f.failed)
    bilayer.save_table(f.done, marker)
    return true, summary, marker
  end
  if status == 0 then marker.status, marker.reason = 1, "no summary written" end
  if run.error then marker.reason = run.error end
  marker.log = run.error and "" or log_tail(f.log)
  bilayer.save_table(f.failed, marker)
  return false, nil, marker
end

local function say(quiet, ...) if not quiet then print(string.format(...)) end end

--- bilayer._run_tasks(tasks, jobs, {quiet=}): runs the tasks not done yet, `jobs` at a time (in
--- the order given); a task interrupted before resumes from its checkpoint. Returns
--- {[id] = {ok=, summary=, marker=, skipped=}} and the list of failed tasks.
function bilayer._run_tasks(tasks, jobs, o)
  o = o or {}
  local out, failed, pending = {}, {}, {}
  for _, task in ipairs(tasks) do
    local state, marker = bilayer._task_state(task)
    if state == "done" then
      out[task.id] = {ok = true, skipped = true, marker = marker,
                      summary = bilayer.load_table(bilayer._task_files(task.prefix).summary)}
    else
      pending[#pending + 1] = task
    end
  end
  local running, nrunning, next_job, count = {}, 0, 1, 0
  local stopping = false -- interrupted: the tasks that end now were stopped by the signal
  local function ended(run, status)
    count = count + 1
    local ok, summary, marker = finish_task(run, status)
    out[run.task.id] = {ok = ok, summary = summary, marker = marker}
    local name = run.task.stem
    if ok then
      say(o.quiet, "  [%d/%d] %s: %.1f s%s", count, #pending, name, marker.wall,
          run.resumed and " (resumed from its checkpoint)" or "")
    elseif stopping then
      failed[#failed + 1] = run.task
      say(o.quiet, "  [%d/%d] %s stopped (status %d), its checkpoint kept", count, #pending, name,
          marker.status)
    else
      failed[#failed + 1] = run.task
      say(o.quiet, "  [%d/%d] %s FAILED (status %d%s): %s", count, #pending, name, marker.status,
          marker.reason and ", " .. marker.reason or "", marker.log)
    end
  end
  -- starts tasks until `jobs` run or none is left; a task that cannot start has ended
  local function fill()
    while next_job <= #pending and nrunning < jobs do
      local run = start_task(pending[next_job])
      next_job = next_job + 1
      if run.pid then
        running[run.pid], nrunning = run, nrunning + 1
      else
        ended(run, 127)
      end
    end
  end
  local function reap(pid, status)
    local run = running[pid]
    if run then
      running[pid], nrunning = nil, nrunning - 1
      ended(run, status)
    end
  end
  -- the loop, as a function: SIGINT or SIGTERM raises "interrupted" inside it (at whatever
  -- instruction it runs), or bilayer.wait returns nil, "interrupted"
  local interrupted = false
  local ok, err = pcall(function()
    fill()
    while next(running) do
      local pid, status = bilayer.wait()
      if not pid then interrupted = status == "interrupted"; break end
      reap(pid, status)
      fill()
    end
  end)
  if not ok then
    if not tostring(err):find("interrupted %(SIG") then error(err, 0) end
    interrupted = true
  end
  if interrupted then
    -- the signal may have come to this process alone (kill, a scheduler, a parent that is not
    -- the terminal): the running tasks get it too, save their checkpoints and end, and the
    -- sweep waits for them, so that none runs on unseen and a rerun finds them stopped
    local sig = tostring(err):find("SIGTERM") and "TERM" or "INT"
    local stopped = nrunning
    stopping = true
    for pid in pairs(running) do bilayer.kill(pid, sig) end
    while next(running) do
      local waited, pid, status = pcall(bilayer.wait)
      if waited and pid then reap(pid, status) elseif waited and status ~= "interrupted" then break end
    end
    error(string.format("sweep interrupted (SIG%s): %d running task(s) stopped and saved their " ..
                        "checkpoints, %d not started; run the same command again to go on " ..
                        "(finished tasks are skipped, stopped ones resume)",
                        sig, stopped, #pending - next_job + 1), 0)
  end
  return out, failed
end

--- bilayer.summary(t): adds t's fields to the summary this process leaves for its sweep (the
--- file BILAYER_SUMMARY names, written when the scenario ends); bilayer.measure_layers adds
--- each species' results. Returns the summary so far.
local summary_table = {}
function bilayer.summary(t)
  if t ~= nil then
    bilayer.check_options("bilayer.summary", {t = t}, {t = "table"})
    for k, v in pairs(t) do summary_table[k] = v end
  end
  return summary_table
end

local sweep_failures = {}

--- Run by the bilayer command when a script has ended: the parameter check, the summary its
--- sweep asked for, and the failures of its sweeps as an error (a non-zero status).
function bilayer._finish()
  bilayer.check_params()
  local checks = bilayer._test_checks -- a test's checks, which it did not finish itself
  if checks and checks.checks > 0 and not checks.finished then checks.finish() end
  local path = os.getenv("BILAYER_SUMMARY")
  if path and path ~= "" then bilayer.save_table(path, summary_table) end
  if #sweep_failures > 0 then
    error(string.format("%d sweep task(s) failed: %s", #sweep_failures,
                        table.concat(sweep_failures, "; ")), 0)
  end
end

-- the planning mode of `bilayer sweep FILE --on ...`: sweeps list their tasks in this file
-- (every process of the study appends to it) and run nothing; tables and figures are not drawn
local function plan_file()
  local p = os.getenv("BILAYER_SWEEP_PLAN")
  return p ~= "" and p or nil
end
function bilayer.planning() return plan_file() ~= nil end

local function append_plan(path, manifest)
  local list = bilayer.load_table(path) or {}
  list[#list + 1] = manifest.dir
  bilayer.save_table(path, list)
end

-- points of a product: every combination of the lists, the first name varying slowest
local function product_points(product)
  local names = {}
  for name in pairs(product) do names[#names + 1] = name end
  table.sort(names)
  local points = {{}}
  for _, name in ipairs(names) do
    local values = product[name]
    if type(values) ~= "table" or #values == 0 then
      bilayer.raise("bilayer.sweep: product." .. name .. " must be a non-empty list")
    end
    local grown = {}
    for _, p in ipairs(points) do
      for _, v in ipairs(values) do
        local q = {}
        for k, x in pairs(p) do q[k] = x end
        q[name] = v
        grown[#grown + 1] = q
      end
    end
    points = grown
  end
  return points
end

local function point_args(scenario, point, extra, output)
  local args = {"scenario", scenario}
  local keys = {}
  for key in pairs(point) do keys[#keys + 1] = key end
  table.sort(keys)
  for _, key in ipairs(keys) do args[#args + 1] = key .. "=" .. tostring(point[key]) end
  for _, a in ipairs(extra or {}) do args[#args + 1] = a end
  if output then
    args[#args + 1] = "output=" .. output
    local given = false -- (a reran task overwrites its output: args' overwrite= is the user's)
    for _, a in ipairs(extra or {}) do given = given or tostring(a):find("^overwrite=") ~= nil end
    if not given then args[#args + 1] = "overwrite=true" end
  end
  return args
end

local sweep_options = {scenario = "string", points = "table", product = "table", dir = "string",
                       jobs = "count", args = "table", stem = "function", cost = "function",
                       seeds = "count", first_seed = "seed", seed = "string", name = "string"}

-- Whether the scenario takes task t's parameters: it is run with them (bilayer.spawn, as the
-- tasks are), in this folder (where the tasks run: it may read files here) and its output, if it
-- takes one, and its log in a folder of its own, until its first sim:run checks them
-- (bilayer._params_only: it then exits, having run nothing); a refusal is exit status 3 and the
-- scenario's message, raised here, before any task is started (2: the command line refused, as
-- a name given twice). Other failures are left to the tasks, whose logs show them.
local function check_task_params(t, scenario, o, takes_output)
  local tmp = os.tmpname()
  os.remove(tmp)
  quiet_mkdir(tmp)
  local args = point_args(scenario, t.point, o.args, takes_output and (tmp .. "/check.h5"))
  local pid = bilayer.spawn(args, {log = tmp .. "/check.log", env = {BILAYER_PARAMS_ONLY = "1",
                                   BILAYER_SUMMARY = "", BILAYER_SWEEP_PLAN = ""}})
  local code
  repeat -- (no other child runs while a manifest is made)
    local waited, status = bilayer.wait()
    if waited == nil and status == "interrupted" then bilayer.kill(pid, "INT") end
    if waited == pid then code = status end
  until code or (waited == nil and status ~= "interrupted")
  local text = read_all(tmp .. "/check.log") or ""
  os.execute("rm -rf " .. shell_quote(tmp))
  if code ~= 3 and code ~= 2 then return end -- (2: the command line's, a name given twice)
  local message = text:gsub("%s+$", ""):match("([^\n]*)$")
  local hint = ""
  if o.seeds and message:find("'" .. t.seed_name .. "'", 1, true) then
    hint = string.format(" (seeds= sets the parameter '%s' of every task; seed= names the " ..
                         "scenario's own seed parameter)", t.seed_name)
  end
  bilayer.raise(string.format("bilayer.sweep: the scenario refuses the parameters of task %s " ..
                              "(%s): %s%s; no task was started", t.stem,
                              table.concat(point_args(scenario, t.point, o.args), " ", 3),
                              message, hint))
end

--- bilayer._sweep_manifest(o): the tasks of a sweep (o as bilayer.sweep's), written to
--- DIR/manifest.lua. Task k (0-based) is point floor(k / seeds) with seed first_seed +
--- k % seeds, so that the same id always runs the same numbers.
function bilayer._sweep_manifest(o)
  o = bilayer.check_options("bilayer.sweep", o, sweep_options, {"scenario", "dir"})
  if (o.points == nil) == (o.product == nil) then
    bilayer.raise("bilayer.sweep: give points= (a list of tables) or product= (name = list), one of them")
  end
  local points = o.points or product_points(o.product)
  local scenario = resolve_scenario(o.scenario)
  local text = read_all(scenario) or ""
  local dir = absolute(o.dir)
  -- output= only for scenarios that take it (the layer scenarios' default_output)
  local takes_output = text:find("default_output", 1, true) or text:find('param("output"', 1, true)
  local seeds, seed_name = o.seeds or 1, o.seed or "seed"
  -- args= are every task's: a name the points (or seeds=, or the sweep's output=) set too
  -- would be given twice
  for _, a in ipairs(o.args or {}) do
    local name = tostring(a):match("^([^=]+)=")
    local set = name == "output" and takes_output or (o.seeds and name == seed_name)
    for _, p in ipairs(points) do set = set or (type(p) == "table" and p[name] ~= nil) end
    if set then
      local who = name == "output" and "the sweep sets for each task" or
                  (o.seeds and name == seed_name) and "seeds= sets" or "the points set"
      bilayer.raise(string.format("bilayer.sweep: args gives %s=, which %s: give it once",
                                  name, who))
    end
  end
  local first_seed = o.first_seed or 1
  local tasks = {}
  for k, p in ipairs(points) do
    if type(p) ~= "table" then bilayer.raise("bilayer.sweep: point " .. k .. " is not a table") end
    for s = 0, seeds - 1 do
      local id = #tasks
      local point = {}
      for name, v in pairs(p) do point[name] = v end
      if o.seeds then point[seed_name] = first_seed + s end
      local stem = o.stem and o.stem(p) or string.format("task%04d", id)
      if o.stem and seeds > 1 then stem = stem .. "_s" .. point[seed_name] end
      local prefix = dir .. "/" .. stem
      local args = point_args(scenario, point, o.args, takes_output and (prefix .. ".h5"))
      tasks[#tasks + 1] = {id = id, point = point, seed = point[seed_name], stem = stem,
                           prefix = prefix, args = args, point_index = k,
                           cost = o.cost and o.cost(p) or nil,
                           key = table.concat(args, "\n") .. "\n" .. checksum(text) .. "\n" ..
                                 bilayer.version}
    end
  end
  -- every set of parameter names is tried once, on its first task, before the manifest is
  -- written (a misspelt name, seeds= on a scenario without that parameter: every task would fail)
  local tried = {}
  for _, t in ipairs(tasks) do
    local names = {}
    for name in pairs(t.point) do names[#names + 1] = name end
    table.sort(names)
    local key = table.concat(names, " ")
    if not tried[key] then
      tried[key] = true
      check_task_params({stem = t.stem, point = t.point, seed_name = seed_name}, scenario, o,
                        takes_output)
    end
  end
  quiet_mkdir(dir)
  local manifest = {name = o.name or dir:match("([^/]+)$"), dir = dir, scenario = scenario,
                    scenario_text = text, args = o.args or {}, seeds = seeds,
                    version = bilayer.version, tasks = tasks, jobs = o.jobs,
                    seed_name = seed_name,
                    executable = bilayer.executable()}
  bilayer.save_table(dir .. "/manifest.lua", manifest)
  return manifest
end

--- results = bilayer.sweep{scenario=, points= or product=, dir=, seeds=, first_seed=1,
---   seed="seed", jobs=2, args={...}, stem=function(point), cost=function(point), name=}
--- Runs the scenario at every point (seeds times, seed=first_seed, first_seed + 1, ...)
--- through the task machinery: DIR/manifest.lua, per task DIR/STEM.h5, .log, .summary.lua
--- and its markers; tasks done before are skipped, interrupted ones resume from their
--- checkpoint. Returns, in the tasks' order, {point=, stem=, file=, status=, wall=, summary=}
--- (summary nil when it failed). Failed tasks do not stop the others; the script that called
--- the sweep then ends with an error naming them.
function bilayer.sweep(o)
  -- a sweep's scenario that runs a sweep itself, asked only whether it takes its parameters
  -- (check_task_params): it has refused none so far, and its own tasks are not run for the
  -- question (checking the names here could refuse one it declares after this call)
  if bilayer._params_only() then os.exit(0, true) end
  local manifest = bilayer._sweep_manifest(o)
  local plan = plan_file()
  if plan then append_plan(plan, manifest) end
  local order = {}
  for k, t in ipairs(manifest.tasks) do order[k] = t end
  if o.cost then table.sort(order, function(a, b) return a.cost > b.cost end) end
  local out, failed = {}, {}
  if plan then
    for _, t in ipairs(manifest.tasks) do
      local state = bilayer._task_state(t)
      out[t.id] = {ok = state == "done", summary = state == "done" and
                   bilayer.load_table(bilayer._task_files(t.prefix).summary) or nil}
    end
  else
    out, failed = bilayer._run_tasks(order, o.jobs or 2)
  end
  local results = {}
  for k, t in ipairs(manifest.tasks) do
    local r = out[t.id] or {}
    results[k] = {point = t.point, stem = t.stem, file = t.prefix .. ".h5", id = t.id,
                  status = r.marker and r.marker.status or (r.ok and 0 or nil),
                  wall = r.marker and r.marker.wall, summary = r.ok and r.summary or nil}
  end
  for _, t in ipairs(failed) do
    sweep_failures[#sweep_failures + 1] = string.format("%s (its log: %s)", t.stem,
                                                        bilayer._task_files(t.prefix).log)
  end
  return results
end

--- bilayer.gnuplot(script): runs gnuplot on a script (data inline, `$D << EOD` blocks); an error
--- if gnuplot fails.
function bilayer.gnuplot(script)
  if bilayer.planning() then return end -- a study being planned draws nothing yet
  local gp = assert(io.popen("gnuplot 2>&1", "w"))
  gp:write(script)
  local ok, _, code = gp:close()
  if not ok then bilayer.raise("gnuplot failed (status " .. tostring(code) .. ")") end
end

--- The inline data block `name` for gnuplot from rows of numbers.
function bilayer.gnuplot_data(name, rows)
  local out = {"$" .. name .. " << EOD"}
  for _, row in ipairs(rows) do
    local cells = {}
    for i, v in ipairs(row) do cells[i] = string.format("%.8g", v) end
    out[#out + 1] = table.concat(cells, " ")
  end
  out[#out + 1] = "EOD\n"
  return table.concat(out, "\n")
end
