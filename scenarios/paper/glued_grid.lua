-- paper/glued_grid.lua: claim 4 read again. The paper says only that the heavy particles are
-- glued; the result depends on the friction coefficient and on the configuration glued. For
-- mu in `mus` and each seed: the perfect lattice glued (config=lattice) and a snapshot of the
-- settled free layer glued (config=snapshot, whose run also measures the free layer first), by
-- paper/glue_point.lua. Writes FIGURES/glued_grid.md: F_free, F_glued and Delta F = F_glued -
-- F_free per point and averaged over the seeds. report=true rebuilds it from an earlier run.
--   bilayer scenario paper/glued_grid.lua [mus=0,0.1,0.25,0.5] [seeds=1,2]
--     [configs=snapshot,lattice] [transient=0.5]
--     [free=2] [settle=0.3] [glued=3] [jobs=2] [dir=results/paper] [figures=docs/reproduction]
--     [report=false] (a rerun keeps the points an earlier, interrupted run finished)
local dir = param("dir", "results/paper")
local figures = param("figures", "docs/reproduction")
local jobs = param("jobs", 2)
local mus = bilayer.numbers(param("mus", "0,0.1,0.25,0.5"))
local seeds = bilayer.numbers(param("seeds", "1,2"))
local configs = {}
for c in tostring(param("configs", "snapshot,lattice")):gmatch("[^,]+") do configs[#configs + 1] = c end
local times = {transient = param("transient", 0.5), free = param("free", 2),
               settle = param("settle", 0.3), glued = param("glued", 3)}
local report = param("report", false)
bilayer.mkdir(figures)
local points = {}
for _, mu in ipairs(mus) do
  for _, seed in ipairs(seeds) do
    for _, config in ipairs(configs) do
      local p = {config = config, mu = mu, seed = seed}
      for k, v in pairs(times) do p[k] = v end
      points[#points + 1] = p
    end
  end
end
local function stem(p) return string.format("%s_mu%g_seed%d", p.config, p.mu, p.seed) end
local sub = dir .. "/glued_grid"
local results
if report then
  results = bilayer._saved_summaries(sub, points, stem)
else
  local t0 = bilayer.clock()
  -- a rerun keeps the points an earlier, interrupted run finished (the sweep skips done tasks)
  results = bilayer.sweep{scenario = "paper/glue_point.lua", dir = sub, points = points, jobs = jobs,
                          stem = stem, cost = function(p)
                            return p.config == "snapshot" and 10 * (p.transient + p.free) or p.glued end}
  print(string.format("glued_grid: done in %.0f s of wall time", bilayer.clock() - t0))
end

-- F_free per (mu, seed) from the snapshot run
local free = {}
for _, r in ipairs(results) do
  if r.summary and r.summary.free then free[r.point.mu .. "/" .. r.point.seed] = r.summary.free end
end
local F = bilayer.fmt_value
local lines = {"| mu | seed | configuration glued | F free | F glued | Delta F = F glued - F free | " ..
               "light T_g glued (J) |", "| --- | --- | --- | --- | --- | --- | --- |"}
-- per (mu, configuration): the mean glued F over the seeds that ran; per mu: the mean free F;
-- Delta F = their difference (the seeds of the two need not be the same)
local glued_by, free_by, keys = {}, {}, {}
local function add(t, key, v, e)
  t[key] = t[key] or {n = 0, v = 0, e2 = 0}
  t[key].n, t[key].v, t[key].e2 = t[key].n + 1, t[key].v + v, t[key].e2 + e^2
end
local function mean(t) return t.v / t.n, math.sqrt(t.e2) / t.n end
for _, r in ipairs(results) do
  local p, s = r.point, r.summary
  local f = free[p.mu .. "/" .. p.seed]
  if s then
    local key = p.mu .. "/" .. p.config
    if not glued_by[key] then keys[#keys + 1] = {mu = p.mu, config = p.config, key = key} end
    add(glued_by, key, s.glued.F, s.glued.F_err)
    if s.free then add(free_by, p.mu, s.free.F, s.free.F_err) end
  end
  if s and f then
    local g = s.glued
    local d, de = g.F - f.F, math.sqrt(g.F_err^2 + f.F_err^2)
    lines[#lines + 1] = string.format("| %g | %d | %s | %s | %s | %s | %.4g |", p.mu, p.seed, p.config,
                                      F(f.F, f.F_err), F(g.F, g.F_err), F(d, de), g.T)
  elseif s then
    lines[#lines + 1] = string.format("| %g | %d | %s | - | %s | - | %.4g |", p.mu, p.seed, p.config,
                                      F(s.glued.F, s.glued.F_err), s.glued.T)
  else
    lines[#lines + 1] = string.format("| %g | %d | %s | not run (%s) | | | |", p.mu, p.seed, p.config,
                                      tostring(r.status))
  end
end
lines[#lines + 1] = ""
lines[#lines + 1] = "Averaged over the seeds that ran (errors combined from each run's block error):"
lines[#lines + 1] = ""
lines[#lines + 1] = "| mu | configuration glued | F free (seeds) | F glued (seeds) | Delta F | F glued - 2.9 |"
lines[#lines + 1] = "| --- | --- | --- | --- | --- | --- |"
table.sort(keys, function(a, b)
  if a.mu ~= b.mu then return a.mu < b.mu end
  return a.config < b.config
end)
for _, k in ipairs(keys) do
  local g, fr = glued_by[k.key], free_by[k.mu]
  local fg, fge = mean(g)
  local ff, ffe = 0 / 0, 0 / 0
  if fr then ff, ffe = mean(fr) end
  lines[#lines + 1] = string.format("| %g | %s | %s (%d) | %s (%d) | %s | %s |", k.mu, k.config,
    F(ff, ffe), fr and fr.n or 0, F(fg, fge), g.n, F(fg - ff, math.sqrt(fge^2 + ffe^2)), F(fg - 2.9, fge))
end
bilayer.write_text(figures .. "/glued_grid.md", table.concat(lines, "\n") .. "\n")
