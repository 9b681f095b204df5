-- paper/mixing_onset.lua: beyond the paper: the onset of mixing against Gamma and f. Each point
-- drives the bilayer at a constant Gamma from the start for `time` s; the order parameter is
-- averaged over the last 0.5 s.
--   bilayer scenario paper/mixing_onset.lua [gammas=2.2,2.4,2.6,2.8,3,3.4,3.8,4.2,4.6] [frequencies=50,70,90]
--     [time=3] [jobs=2] [dir=results/paper] [figures=docs/reproduction]
local dir = param("dir", "results/paper")
local figures = param("figures", "docs/reproduction")
local jobs = param("jobs", 2)
local time = param("time", 3)
local gammas = param("gammas", "2.2,2.4,2.6,2.8,3,3.4,3.8,4.2,4.6")
local frequencies = param("frequencies", "50,70,90")
local seed = param("seed", 1)
bilayer.mkdir(figures)
local points, fs = {}, {}
for _, f in ipairs(bilayer.numbers(frequencies)) do
  fs[#fs + 1] = f
  for _, g in ipairs(bilayer.numbers(gammas)) do
    points[#points + 1] = {gamma0 = g, gamma1 = g, ramp = 0, hold0 = time,
                           hold1 = 0, back = false, f = f, seed = seed}
  end
end
print(string.format("mixing onset: %d points, %g s each, %d at a time", #points, time, jobs))
local t0 = bilayer.clock()
local results = bilayer.sweep{scenario = "paper/ramp.lua", dir = dir .. "/mixing_onset",
                              points = points, jobs = jobs, cost = function(p) return p.gamma0 end,
                              stem = function(p) return string.format("g%.2f_f%g", p.gamma0, p.f) end}
print(string.format("mixing onset: done in %.0f s of wall time", bilayer.clock() - t0))
local lines = {"| Gamma | " .. table.concat(fs, " Hz | ") .. " Hz |",
               "| --- |" .. string.rep(" --- |", #fs)}
local by = {}
for _, r in ipairs(results) do
  by[r.point.gamma0] = by[r.point.gamma0] or {}
  by[r.point.gamma0][r.point.f] = r.summary and r.summary.mixing_end or 0 / 0
end
local gs = {}
for g in pairs(by) do gs[#gs + 1] = g end
table.sort(gs)
local script = {"set terminal pngcairo size 900,650 noenhanced", "set grid", "set key top left",
                "set output '" .. figures .. "/mixing_onset.png'", "set xlabel 'Gamma (constant)'",
                string.format("set ylabel 'mixing order parameter after %g s'", time)}
for _, g in ipairs(gs) do
  local cells = {}
  for k, f in ipairs(fs) do cells[k] = string.format("%.3f", by[g][f]) end
  lines[#lines + 1] = string.format("| %g | %s |", g, table.concat(cells, " | "))
end
local plots = {}
for k, f in ipairs(fs) do
  local rows = {}
  for _, g in ipairs(gs) do rows[#rows + 1] = {g, by[g][f]} end
  script[#script + 1] = bilayer.gnuplot_data("O" .. k, rows)
  plots[#plots + 1] = string.format("$O%d u 1:2 w lp pt 7 lw 2 t 'f = %g Hz'", k, f)
end
script[#script + 1] = "plot " .. table.concat(plots, ", ")
bilayer.write_text(figures .. "/mixing_onset.md", table.concat(lines, "\n") .. "\n")
bilayer.gnuplot(table.concat(script, "\n") .. "\n")
print("wrote " .. figures .. "/mixing_onset.png")
