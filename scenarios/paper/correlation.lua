-- paper/correlation.lua: claim 10 read again: the light layer's velocity correlations as the
-- report measured them (instantaneous velocities, 0.75 mm bins, C_par and C_perp in units of
-- <vx^2>) and as a particle-tracking experiment would (displacements over a 1/60 s camera
-- frame, one-diameter bins, C = <v_i . v_j> in units of <v^2>), at mu = 0.5 and mu = 0.
-- Writes FIGURES/correlation.md and FIGURES/correlation.png. report=true rebuilds them from
-- the summaries of an earlier run.
--   bilayer scenario paper/correlation.lua [mus=0.5,0] [time=2.5] [transient=0.5] [seed=1]
--     [jobs=2] [dir=results/paper] [figures=docs/reproduction] [report=false]
local dir = param("dir", "results/paper")
local figures = param("figures", "docs/reproduction")
local jobs = param("jobs", 2)
local mus = bilayer.numbers(param("mus", "0.5,0"))
local time = param("time", 2.5)
local transient = param("transient", 0.5)
local seed = param("seed", 1)
local report = param("report", false)
local point = param("point", false) -- set by the sweep: run one point
local summary = param("summary", "none")
local d = 2 * bilayer.paper.radius

if point then
  local sim, _, light = bilayer.baseline{mu = param("mu", 0.5), seed = seed}
  bilayer.default_output(sim, "correlation", 1)
  local inst = sim:observe("correlation", {species = light, start = transient, interval = 0.0113})
  -- frames 1/60 s long, one every 0.0339 s (incommensurate with the plate's 0.02 s)
  local camera = sim:observe("correlation", {species = light, start = transient, interval = 0.0339,
                                             frame = 1 / 60, rmax = 10 * d, bins = 10})
  local camera_inst = sim:observe("correlation", {species = light, start = transient,
                                                  interval = 0.0113, rmax = 10 * d, bins = 10})
  sim:run{time = time}
  local out = {}
  for name, o in pairs{inst = inst, camera = camera, camera_inst = camera_inst} do
    local r = o:result()
    out[name] = {r = r.r, C = r.C, C_err = r.C_err, C_par = r.C_par, C_par_err = r.C_par_err,
                 C_perp = r.C_perp, C_perp_err = r.C_perp_err, pairs = r.pairs, v2 = r.v2}
  end
  if summary ~= "none" then bilayer.save_table(summary, out) end
  return
end

bilayer.mkdir(figures)
local points = {}
for _, mu in ipairs(mus) do
  points[#points + 1] = {point = true, mu = mu, seed = seed, time = time, transient = transient}
end
local function stem(p) return string.format("mu%g_seed%d", p.mu, p.seed) end
local sub = dir .. "/correlation"
local results
if report then
  results = {}
  for k, p in ipairs(points) do
    local ok, s = pcall(dofile, sub .. "/" .. stem(p) .. ".lua")
    results[k] = {point = p, summary = ok and s or nil, status = ok and 0 or "no summary"}
  end
else
  results = bilayer.sweep{scenario = "paper/correlation.lua", dir = sub, points = points,
                          jobs = jobs, stem = stem}
end

local lines = {"| mu | velocities | bin (mm) | C_par / <vx^2> | C_perp / <vx^2> | C = <v_i . v_j> / <v^2> | pairs |",
               "| --- | --- | --- | --- | --- | --- | --- |"}
local script = {"set terminal pngcairo size 900,650 noenhanced", "set grid", "set key top right",
                "set output '" .. figures .. "/correlation.png'",
                "set xlabel 'r / d (d = 3 mm)'", "set ylabel 'C(r) = <v_i . v_j> / <v^2>'",
                "set xrange [0:10]", "set yrange [-0.05:*]"}
local plots = {}
for k, res in ipairs(results) do
  local s, mu = res.summary, res.point.mu
  if s then
    for _, which in ipairs{{"camera", "1/60 s frames"}, {"camera_inst", "instantaneous"}} do
      local c = s[which[1]]
      for b = 1, math.min(3, #c.r) do
        lines[#lines + 1] = string.format("| %g | %s | %.0f-%.0f | %.4f +- %.4f | %.4f +- %.4f | %.4f +- %.4f | %d |",
          mu, which[2], 1e3 * (c.r[b] - d / 2), 1e3 * (c.r[b] + d / 2), c.C_par[b], c.C_par_err[b],
          c.C_perp[b], c.C_perp_err[b], c.C[b], c.C_err[b], c.pairs[b])
      end
      local rows = {}
      for b = 1, #c.r do rows[b] = {c.r[b] / d, c.C[b], c.C_err[b]} end
      script[#script + 1] = bilayer.gnuplot_data("C" .. k .. which[1], rows)
      plots[#plots + 1] = string.format("$C%d%s u 1:2:3 w yerrorlines t 'mu = %g, %s, d bins'", k,
                                        which[1], mu, which[2])
    end
    local c = s.inst
    local rows = {}
    for b = 1, #c.r do
      if c.pairs[b] >= 100 then rows[#rows + 1] = {c.r[b] / d, c.C[b], c.C_err[b]} end
    end
    script[#script + 1] = bilayer.gnuplot_data("I" .. k, rows)
    plots[#plots + 1] = string.format("$I%d u 1:2:3 w yerrorbars pt 7 ps 0.5 t 'mu = %g, instantaneous, d/4 bins'", k, mu)
    for b = 1, #c.r do
      if c.pairs[b] >= 100 then -- the report's reading: the first bin with pairs enough
        local w = c.r[2] - c.r[1]
        lines[#lines + 1] = string.format("| %g | instantaneous (the report's bins) | %.2f-%.2f | %.4f +- %.4f | %.4f +- %.4f | %.4f +- %.4f | %d |",
          mu, 1e3 * (c.r[b] - w / 2), 1e3 * (c.r[b] + w / 2), c.C_par[b], c.C_par_err[b],
          c.C_perp[b], c.C_perp_err[b], c.C[b], c.C_err[b], c.pairs[b])
        break
      end
    end
  else
    lines[#lines + 1] = string.format("| %g | failed (%s) | | | | | |", mu, tostring(res.status))
  end
end
bilayer.write_text(figures .. "/correlation.md", table.concat(lines, "\n") .. "\n")
script[#script + 1] = "plot " .. table.concat(plots, ", ") .. ", 0 w l lc rgb 'black' notitle"
if #plots > 0 then bilayer.gnuplot(table.concat(script, "\n") .. "\n") end
print("wrote " .. figures .. "/correlation.png")
