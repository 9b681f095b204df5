-- paper/all.lua: rebuilds every result of docs/reproduction.md: each scenario of
-- scenarios/paper in turn, each running its points `jobs` at a time. Writes the wall time of
-- each to docs/reproduction/rebuild.md.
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
bilayer.write_text(figures .. "/rebuild.md", table.concat(lines, "\n") .. "\n")
if failed > 0 then error(failed .. " paper scenario(s) failed") end
