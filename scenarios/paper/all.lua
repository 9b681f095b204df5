-- paper/all.lua: rebuilds every result of docs/reproduction.md: each scenario of
-- scenarios/paper in turn, each running its points `jobs` at a time. Writes the wall time of
-- each to docs/reproduction/rebuild.md. Through `bilayer sweep paper/all.lua` (every task of
-- every scenario in one pool, then this file again to draw the tables, running nothing) the
-- table holds each scenario's tasks and task-seconds from the sweep's markers instead.
--   bilayer scenario paper/all.lua [jobs=2] [dir=results/paper] [figures=docs/reproduction]
--     [only=baseline,coverage,...] [short=false]
local dir = param("dir", "results/paper")
local figures = param("figures", "docs/reproduction")
local jobs = param("jobs", 2)
local only = param("only", "baseline,restitution,coverage,mass_ratio,glued,frequency,friction," ..
                           "mixing,mixing_onset,finite_size,glued_grid,mixing_after,reread")
local short = param("short", false)  -- seconds instead of minutes: the tests' version
bilayer.mkdir(figures)
local short_args = {
  baseline = {"time=0.3", "transient=0.1", "seeds=1"},
  restitution = {"time=0.2", "transient=0.1", "values=0.5,0.7"},
  coverage = {"time=0.2", "transient=0.1", "values=0.1,0.3"},
  mass_ratio = {"time=0.2", "transient=0.1", "values=0.25,1", "coverages=0.2"},
  glued = {"time=0.2", "transient=0.1", "checks=false"},
  frequency = {"time=0.2", "transient=0.1", "values=50,90"},
  friction = {"time=0.2", "transient=0.1", "values=0,1"},
  mixing = {"ramp=0.1", "hold0=0.05", "hold1=0.05", "hold2=0.05", "high=3", "long_hold=0.1"},
  mixing_onset = {"time=0.1", "gammas=2.2,3", "frequencies=50"},
  finite_size = {"time=0.1", "transient=0.05", "sizes=20,30"},
  glued_grid = {"mus=0,0.5", "seeds=1", "transient=0.03", "free=0.05", "settle=0.02", "glued=0.05"},
  mixing_after = {"hold=0.1", "hold_other=0.05", "hold_untouched=0.05", "window=0.05", "ramp=0.03",
                  "hold0=0.02", "hold1=0.02"},
  reread = {"time=0.1", "transient=0.03", "draws=20000"},
}
local lines = {"| scenario | command | wall time (s) | status |", "| --- | --- | --- | --- |"}
local t_all = bilayer.clock()
local failed = 0
for name in tostring(only):gmatch("[^,]+") do
  local args = {"scenario", "paper/" .. name .. ".lua", "dir=" .. dir, "figures=" .. figures,
                "jobs=" .. jobs}
  if short then
    for _, a in ipairs(short_args[name] or error("unknown paper scenario '" .. name .. "'")) do
      args[#args + 1] = a
    end
  end
  local t0 = bilayer.clock()
  bilayer.spawn(args)
  local _, status = bilayer.wait()
  local wall = bilayer.clock() - t0
  if status ~= 0 then failed = failed + 1 end
  lines[#lines + 1] = string.format("| %s | `bilayer %s` | %.0f | %s |", name,
                                    table.concat(args, " "), wall, status == 0 and "ok" or
                                    ("failed (" .. status .. ")"))
  print(string.format("== %s: %.0f s, status %d", name, wall, status))
end
lines[#lines + 1] = string.format("| all | `bilayer scenario paper/all.lua` | %.0f | %s |",
                                  bilayer.clock() - t_all, failed == 0 and "ok" or (failed .. " failed"))

-- under `bilayer sweep` this pass only drew the tables (its wall times are those of reading
-- summaries): the cost of each scenario is what its tasks' done markers say
local function sweep_costs()
  local ok, study = pcall(bilayer._load_study, dir)
  if not ok then return nil end
  local root = bilayer._absolute(dir) .. "/"
  local by, order = {}, {}
  for _, task in ipairs(study.tasks) do
    local name = task.prefix:sub(1, #root) == root and task.prefix:sub(#root + 1):match("^[^/]+")
    local state, marker = bilayer._task_state(task)
    if name then
      if not by[name] then by[name] = {tasks = 0, done = 0, seconds = 0}; order[#order + 1] = name end
      local b = by[name]
      b.tasks = b.tasks + 1
      if state == "done" then b.done, b.seconds = b.done + 1, b.seconds + (marker.wall or 0) end
    end
  end
  local out = {"Run through `bilayer sweep paper/all.lua`: every task of every scenario in one pool; task-seconds are the tasks' own wall times (one core each), " ..
               "from their done markers. The study's wall time is the one the sweep prints.", "",
               "| scenario | tasks done | task-seconds |", "| --- | --- | --- |"}
  local total, tasks = 0, 0
  for _, name in ipairs(order) do
    local b = by[name]
    out[#out + 1] = string.format("| %s | %d of %d | %.0f |", name, b.done, b.tasks, b.seconds)
    total, tasks = total + b.seconds, tasks + b.done
  end
  out[#out + 1] = string.format("| all | %d | %.0f |", tasks, total)
  return out
end
if os.getenv("BILAYER_SWEEP_PLAN") then lines = sweep_costs() or lines end
bilayer.write_text(figures .. "/rebuild.md", table.concat(lines, "\n") .. "\n")
if failed > 0 then error(failed .. " paper scenario(s) failed") end
