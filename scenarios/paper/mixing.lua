-- paper/mixing.lua: claim 7: Gamma ramped from 2 to 3.5 and back (mixing above 2.5, and does it
-- undo?), the same with a long hold (long_hold= s) at the top, and a control ramp to 2.4 and
-- back; the mixing order parameter against time and against Gamma.
--   bilayer scenario paper/mixing.lua [high=3.5] [low=2.4] [ramp=6] [dir=results/paper]
--     [figures=docs/reproduction] [jobs=2] [seed=1]
local dir = param("dir", "results/paper")
local figures = param("figures", "docs/reproduction")
local jobs = param("jobs", 2)
local high = param("high", 3.5)
local low = param("low", 2.4)
local ramp = param("ramp", 6)
local hold0 = param("hold0", 1)
local hold1 = param("hold1", 2)
local hold2 = param("hold2", 3)
local long_hold = param("long_hold", 10)
local seed = param("seed", 1)
bilayer.mkdir(figures)
local points = {}
for _, g in ipairs{high, low} do
  points[#points + 1] = {gamma0 = 2, gamma1 = g, ramp = ramp, hold0 = hold0, hold1 = hold1,
                         hold2 = hold2, back = true, seed = seed}
end
if long_hold > 0 then
  points[#points + 1] = {gamma0 = 2, gamma1 = high, ramp = ramp, hold0 = hold0, hold1 = long_hold,
                         hold2 = hold2, back = true, seed = seed}
end
print(string.format("mixing: Gamma 2 -> %g -> 2 and 2 -> %g -> 2, ramps of %g s", high, low, ramp))
local t0 = bilayer.clock()
local results = bilayer.sweep{scenario = "paper/ramp.lua", dir = dir .. "/mixing", points = points,
                              jobs = jobs, stem = function(p) return string.format("to%.2f_hold%g", p.gamma1, p.hold1) end,
                              cost = function(p) return 2 * p.ramp + p.hold0 + p.hold1 + p.hold2 end}
print(string.format("mixing: done in %.0f s of wall time", bilayer.clock() - t0))
local lines = {"| ramp | mixing at Gamma = 2 (start) | at the top | back at Gamma = 2 (end) | " ..
               "guard warnings | simulated (s) | wall (s) |", "| --- | --- | --- | --- | --- | --- | --- |"}
local script = {"set terminal pngcairo size 900,650 noenhanced", "set grid", "set key top left"}
local p_t, p_g = {}, {}
for k, r in ipairs(results) do
  local s = r.summary
  if s then
    lines[#lines + 1] = string.format("| 2 -> %g (held %g s) -> 2 | %.3f | %.3f | %.3f | %d | %g | %.0f |",
      s.parameters.gamma1, s.parameters.hold1, s.mixing_start, s.mixing_top, s.mixing_end, s.guard_warnings,
      s.time[#s.time], s.wall)
    local rows, rows_g = {}, {}
    for i = 1, #s.time do rows[i] = {s.time[i], s.mixing[i]} end
    for i = 1, math.min(#s.gamma, #s.time) do rows_g[i] = {s.gamma[i], s.mixing[i]} end
    script[#script + 1] = bilayer.gnuplot_data("M" .. k, rows) .. bilayer.gnuplot_data("G" .. k, rows_g)
    p_t[#p_t + 1] = string.format("$M%d u 1:2 w l lw 2 t 'Gamma 2 -> %g (held %g s) -> 2'", k,
                                  s.parameters.gamma1, s.parameters.hold1)
    p_g[#p_g + 1] = string.format("$G%d u 1:2 w l lw 1 t 'Gamma 2 -> %g (held %g s) -> 2'", k,
                                  s.parameters.gamma1, s.parameters.hold1)
  else
    lines[#lines + 1] = string.format("| 2 -> %g -> 2 | failed (status %s) | | | | | |",
                                      r.point.gamma1, tostring(r.status))
  end
end
bilayer.write_text(figures .. "/mixing.md", table.concat(lines, "\n") .. "\n")
script[#script + 1] = "set output '" .. figures .. "/mixing_time.png'"
script[#script + 1] = "set xlabel 't (s)'\nset ylabel 'mixing order parameter (fraction of light below the heavy layer)'"
script[#script + 1] = "plot " .. table.concat(p_t, ", ")
script[#script + 1] = "set output '" .. figures .. "/mixing_gamma.png'"
script[#script + 1] = "set xlabel 'Gamma (instantaneous, during the ramps)'"
script[#script + 1] = "set arrow 1 from 2.5, graph 0 to 2.5, graph 1 nohead dt 3"
script[#script + 1] = "plot " .. table.concat(p_g, ", ")
bilayer.gnuplot(table.concat(script, "\n") .. "\n")
print("wrote " .. figures .. "/mixing_time.png, " .. figures .. "/mixing_gamma.png")
