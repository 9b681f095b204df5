-- paper/glued_grid.lua: claim 4 read again. The paper says only that the heavy particles are
-- glued; the result depends on the friction coefficient and on the configuration glued. For
-- mu in `mus` and each seed: the perfect lattice glued (config=lattice) and a snapshot of the
-- settled free layer glued (config=snapshot, whose run also measures the free layer first), by
-- paper/glue_point.lua. Writes FIGURES/glued_grid.md: F_free, F_glued and Delta F = F_glued -
-- F_free per point and averaged over the seeds. report=true rebuilds it from an earlier run.
--   bilayer scenario paper/glued_grid.lua [mus=0,0.1,0.25,0.5] [seeds=1,2]
--     [configs=snapshot,lattice] [transient=0.5]
--     [free=2] [settle=0.3] [glued=3] [jobs=2] [dir=results/paper] [figures=docs/reproduction]
--     [report=false] [resume=false]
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
local resume = param("resume", false) -- keep the points an earlier, interrupted run finished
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
  results = {}
  for k, p in ipairs(points) do
    local ok, s = pcall(dofile, sub .. "/" .. stem(p) .. ".lua")
    results[k] = {point = p, summary = ok and s or nil, status = ok and 0 or "no summary"}
  end
else
  local t0 = bilayer.clock()
  local todo, done = {}, {}
  for k, p in ipairs(points) do
    local ok, s = false, nil
    if resume then ok, s = pcall(dofile, sub .. "/" .. stem(p) .. ".lua") end
    if ok then done[k] = {point = p, summary = s, status = 0} else todo[#todo + 1] = p end
  end
  local ran = bilayer.sweep{scenario = "paper/glue_point.lua", dir = sub, points = todo, jobs = jobs,
                            stem = stem, cost = function(p)
                              return p.config == "snapshot" and 10 * (p.transient + p.free) or p.glued end}
  results = {}
  local j = 1
  for k = 1, #points do
    if done[k] then results[k] = done[k] else results[k], j = ran[j], j + 1 end
  end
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
local mean = {}
for _, r in ipairs(results) do
  local p, s = r.point, r.summary
  local f = free[p.mu .. "/" .. p.seed]
  if s and f then
    local g = s.glued
    local d, de = g.F - f.F, math.sqrt(g.F_err^2 + f.F_err^2)
    lines[#lines + 1] = string.format("| %g | %d | %s | %s | %s | %s | %.4g |", p.mu, p.seed, p.config,
                                      F(f.F, f.F_err), F(g.F, g.F_err), F(d, de), g.T)
    local key = p.mu .. "/" .. p.config
    mean[key] = mean[key] or {mu = p.mu, config = p.config, n = 0, F = 0, F_e2 = 0, d = 0, d_e2 = 0,
                              free = 0, free_e2 = 0}
    local m = mean[key]
    m.n, m.F, m.F_e2, m.d, m.d_e2 = m.n + 1, m.F + g.F, m.F_e2 + g.F_err^2, m.d + d, m.d_e2 + de^2
    m.free, m.free_e2 = m.free + f.F, m.free_e2 + f.F_err^2
  else
    lines[#lines + 1] = string.format("| %g | %d | %s | failed (%s) | | | |", p.mu, p.seed, p.config,
                                      tostring(r.status))
  end
end
lines[#lines + 1] = ""
lines[#lines + 1] = "Averaged over the seeds (errors combined from each seed's block error):"
lines[#lines + 1] = ""
lines[#lines + 1] = "| mu | configuration glued | F free | F glued | Delta F | F glued - 2.9 |"
lines[#lines + 1] = "| --- | --- | --- | --- | --- | --- |"
local keys = {}
for k in pairs(mean) do keys[#keys + 1] = k end
table.sort(keys, function(a, b)
  local ma, mb = mean[a], mean[b]
  if ma.mu ~= mb.mu then return ma.mu < mb.mu end
  return ma.config < mb.config
end)
for _, k in ipairs(keys) do
  local m = mean[k]
  local fg, fge = m.F / m.n, math.sqrt(m.F_e2) / m.n
  lines[#lines + 1] = string.format("| %g | %s | %s | %s | %s | %s |", m.mu, m.config,
    F(m.free / m.n, math.sqrt(m.free_e2) / m.n), F(fg, fge), F(m.d / m.n, math.sqrt(m.d_e2) / m.n),
    F(fg - 2.9, fge))
end
bilayer.write_text(figures .. "/glued_grid.md", table.concat(lines, "\n") .. "\n")
