-- paper/mixing_after.lua: claim 7 read again: what stays mixed after Gamma returns to 2. Gamma
-- 2 (0.5 s) -> 3.5 over 3 s, 2 s held, back to 2 over 3 s, then 20 s held at 2 with the light
-- layer's F and T_g in 2.5 s windows and the counts of light centres in the heavy layer and
-- heavy centres above it; the same with an instant drop from 3.5 to 2 and at mu = 0 (10 s held);
-- and untouched runs at Gamma = 2 (mu = 0.5 and 0, 10 s measured) as the baseline of every
-- number. The ramps are half as long as paper/mixing.lua's to fit the runs on a shared machine. Writes FIGURES/mixing_after.md and
-- FIGURES/mixing_after.png. report=true rebuilds both from the summaries of an earlier run.
--   bilayer scenario paper/mixing_after.lua [hold=20] [hold_other=10] [window=2.5] [ramp=3] [hold0=0.5]
--     [hold1=2] [seed=1] [jobs=2]
--     [dir=results/paper] [figures=docs/reproduction] [report=false]
local dir = param("dir", "results/paper")
local figures = param("figures", "docs/reproduction")
local jobs = param("jobs", 2)
local hold = param("hold", 20)        -- s at Gamma = 2 after the ramp back (mu = 0.5)
local hold_other = param("hold_other", 10) -- the same after the drop and at mu = 0
local window = param("window", 2.5)
local ramp = param("ramp", 3)
local hold0 = param("hold0", 0.5)
local hold1 = param("hold1", 2)
local seed = param("seed", 1)
local report = param("report", false)
bilayer.mkdir(figures)
local function cycle(mu, drop, h)
  return {gamma0 = 2, gamma1 = 3.5, ramp = ramp, hold0 = hold0, hold1 = hold1, hold2 = h, back = true,
          drop = drop, mu = mu, window = window, seed = seed}
end
local function untouched(mu)
  return {gamma0 = 2, gamma1 = 2, ramp = 0, hold0 = hold0, hold1 = 0, hold2 = hold_other, back = true,
          drop = false, mu = mu, window = window, seed = seed}
end
local points = {cycle(0.5, false, hold), cycle(0.5, true, hold_other), cycle(0, false, hold_other),
                untouched(0.5), untouched(0)}
local function label(p)
  if p.gamma1 == p.gamma0 then return string.format("untouched, mu = %g", p.mu) end
  return string.format("2 -> 3.5 -> 2 %s, mu = %g", p.drop and "(drop at once)" or "(ramp back)", p.mu)
end
local function stem(p)
  return (p.gamma1 == p.gamma0 and "untouched" or (p.drop and "drop" or "ramp")) .. "_mu" .. p.mu
end
local results
local sub = dir .. "/mixing_after"
if report then
  results = {}
  for k, p in ipairs(points) do
    local ok, s = pcall(dofile, sub .. "/" .. stem(p) .. ".lua")
    results[k] = {point = p, summary = ok and s or nil, status = ok and 0 or "no summary"}
  end
else
  local t0 = bilayer.clock()
  results = bilayer.sweep{scenario = "paper/ramp.lua", dir = sub, points = points, jobs = jobs,
                          stem = stem, cost = function(p)
                            return p.hold0 + 2 * p.ramp + p.hold1 + p.hold2 end}
  print(string.format("mixing_after: done in %.0f s of wall time", bilayer.clock() - t0))
end

-- mean and standard error of a count over a time window (samples 0.05 s apart; the error
-- from 10 blocks, the counts being correlated over a few tenths of a second)
local function window_mean(s, key, a, b)
  local v = {}
  for k = 1, #s.track.time do
    local t = s.track.time[k] - s.t_return
    if t >= a and t < b then v[#v + 1] = s.track[key][k] end
  end
  local nb, means = 10, {}
  local per = #v // nb
  if per < 1 then return 0 / 0, 0 / 0 end
  local sum = 0
  for j = 1, nb do
    local m = 0
    for i = (j - 1) * per + 1, j * per do m = m + v[i] end
    means[j] = m / per
    sum = sum + means[j]
  end
  local mean, var = sum / nb, 0
  for j = 1, nb do var = var + (means[j] - mean)^2 end
  return mean, math.sqrt(var / (nb * (nb - 1)))
end

local F = bilayer.fmt_value
local lines = {"Windows after the return to Gamma = 2 (t = 0 at the end of the ramp back, or at the drop; " ..
               "for the untouched runs, hold0 after the start). Counts: light centres below the heavy layer's " ..
               "mean height + R (in or under it), heavy centres above that height; means over the window " ..
               "with 10-block errors.", "",
               "| run | window (s) | light F | light T_g (J) | light in the heavy layer | heavy above it |",
               "| --- | --- | --- | --- | --- | --- |"}
local script = {"set terminal pngcairo size 900,900 noenhanced", "set grid", "set key top right",
                "set output '" .. figures .. "/mixing_after.png'", "set multiplot layout 2,1",
                "set xlabel 't after the return to Gamma = 2 (s)'"}
local p_in, p_up = {}, {}
for k, r in ipairs(results) do
  local s = r.summary
  if s then
    for _, w in ipairs(s.windows) do
      local a, b = w[1], w[2]
      local ni, ni_e = window_mean(s, "light_in", a, b)
      local nh, nh_e = window_mean(s, "heavy_above", a, b)
      lines[#lines + 1] = string.format("| %s | %.0f-%.0f | %s | %.4g +- %.2g | %.1f +- %.1f | %.1f +- %.1f |",
        label(r.point), a, b, F(w[3], w[4]), w[5], w[6], ni, ni_e, nh, nh_e)
    end
    local rows_i, rows_h = {}, {}
    for i = 1, #s.track.time do
      local t = s.track.time[i] - s.t_return
      if t >= 0 then
        rows_i[#rows_i + 1] = {t, s.track.light_in[i]}
        rows_h[#rows_h + 1] = {t, s.track.heavy_above[i]}
      end
    end
    script[#script + 1] = bilayer.gnuplot_data("I" .. k, rows_i) .. bilayer.gnuplot_data("H" .. k, rows_h)
    p_in[#p_in + 1] = string.format("$I%d u 1:2 w l t '%s'", k, label(r.point))
    p_up[#p_up + 1] = string.format("$H%d u 1:2 w l t '%s'", k, label(r.point))
  else
    lines[#lines + 1] = string.format("| %s | failed (%s) | | | | |", label(r.point), tostring(r.status))
  end
end
bilayer.write_text(figures .. "/mixing_after.md", table.concat(lines, "\n") .. "\n")
script[#script + 1] = "set ylabel 'light centres in the heavy layer (of 504)'"
script[#script + 1] = "plot " .. table.concat(p_in, ", ")
script[#script + 1] = "set ylabel 'heavy centres above the heavy layer (of 2500)'"
script[#script + 1] = "plot " .. table.concat(p_up, ", ")
script[#script + 1] = "unset multiplot"
if #p_in > 0 then bilayer.gnuplot(table.concat(script, "\n") .. "\n") end
print("wrote " .. figures .. "/mixing_after.png")
