-- paper/mixing_after.lua: claim 7 read again: what stays mixed after Gamma returns to 2. Gamma
-- 2 (0.5 s) -> 3.5 over 3 s, 2 s held, back to 2 over 3 s, then 20 s held at 2 with the light
-- layer's F and T_g in 2.5 s windows and the counts of light centres in the heavy layer and
-- heavy centres above it; the same with an instant drop from 3.5 to 2 and at mu = 0 (10 s held);
-- and untouched runs at Gamma = 2 (mu = 0.5 and 0, 10 s measured) as the baseline of every
-- number. The ramps are half as long as paper/mixing.lua's to fit the runs on a shared machine. Writes FIGURES/mixing_after.md and
-- FIGURES/mixing_after.png. report=true rebuilds both from the summaries of an earlier run.
--   bilayer scenario paper/mixing_after.lua [hold=20] [hold_other=10] [hold_untouched=10] [window=2.5] [ramp=3] [hold0=0.5]
--     [hold1=2] [seed=1] [jobs=2]
--     [dir=results/paper] [figures=docs/reproduction] [report=false]
local dir = param("dir", "results/paper")
local figures = param("figures", "docs/reproduction")
local jobs = param("jobs", 2)
local hold = param("hold", 20)        -- s at Gamma = 2 after the ramp back (mu = 0.5)
local hold_other = param("hold_other", 10) -- the same after the drop and at mu = 0
local hold_untouched = param("hold_untouched", 10) -- the untouched runs' measured time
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
  return {gamma0 = 2, gamma1 = 2, ramp = 0, hold0 = hold0, hold1 = 0, hold2 = hold_untouched, back = true,
          drop = false, mu = mu, window = window, seed = seed}
end
local points = {cycle(0.5, false, hold), cycle(0.5, true, hold_other), cycle(0, false, hold_other),
                untouched(0.5), untouched(0)}
local label
function label(p, s)
  if s and s.partial then return label(p) .. " (unfinished: 0.5 s frames)" end
  if p.gamma1 == p.gamma0 then return string.format("untouched, mu = %g", p.mu) end
  return string.format("2 -> 3.5 -> 2 %s, mu = %g", p.drop and "(drop within one period)" or "(ramp back)", p.mu)
end
local function stem(p)
  return (p.gamma1 == p.gamma0 and "untouched" or (p.drop and "drop" or "ramp")) .. "_mu" .. p.mu
end
local results
local sub = dir .. "/mixing_after"
-- A run that did not finish (report=true): the counts from the particle frames its HDF5 file
-- holds (every 0.5 s), through `bilayer export`; no windows of F and T_g.
local R = bilayer.paper.radius
local function from_frames(p)
  local h5, dump = sub .. "/" .. stem(p) .. ".h5", sub .. "/" .. stem(p) .. ".partial.dump"
  -- a copy: a file still being written does not open in place (HDF5's lock)
  local copy = sub .. "/" .. stem(p) .. ".partial.h5"
  local src, dst = io.open(h5, "rb"), io.open(copy, "wb")
  if not (src and dst) then return nil end
  while true do
    local block = src:read(1 << 20)
    if not block then break end
    dst:write(block)
  end
  src:close()
  dst:close()
  bilayer.spawn({"export", copy, dump, "--overwrite"}, {log = sub .. "/" .. stem(p) .. ".export.log"})
  local _, status = bilayer.wait()
  os.remove(copy)
  local f = status == 0 and io.open(dump)
  if not f then return nil end
  local t_ret = p.hold0 + p.ramp + p.hold1 + (p.drop and 1 / 50 or p.ramp)
  local s = {track = {time = {}, light_in = {}, heavy_above = {}}, windows = {}, t_return = t_ret,
             partial = true}
  local function frame(t, zs)
    local zh, nh = 0, 0
    for _, a in ipairs(zs) do if a[1] == 1 then zh, nh = zh + a[2], nh + 1 end end
    zh = zh / nh
    local n_in, n_above = 0, 0
    for _, a in ipairs(zs) do
      if a[1] == 2 and a[2] < zh + R then n_in = n_in + 1 end
      if a[1] == 1 and a[2] > zh + R then n_above = n_above + 1 end
    end
    local k = #s.track.time + 1
    s.track.time[k], s.track.light_in[k], s.track.heavy_above[k] = t, n_in, n_above
  end
  local t, zs, mode = nil, {}, nil
  for line in f:lines() do
    if line:find("^ITEM: TIMESTEP") then
      if t and #zs > 0 then frame(t, zs) end
      zs, mode = {}, "step"
    elseif line:find("^ITEM: ATOMS") then mode = "atoms"
    elseif line:find("^ITEM") then mode = nil
    elseif mode == "step" then t, mode = tonumber(line) * bilayer.paper.dt, nil
    elseif mode == "atoms" then
      local _, ty, _, _, z = line:match("^(%S+) (%S+) (%S+) (%S+) (%S+)")
      zs[#zs + 1] = {tonumber(ty), tonumber(z)}
    end
  end
  if t and #zs > 0 then frame(t, zs) end
  f:close()
  os.remove(dump)
  return s
end

if report then
  results = bilayer._saved_summaries(sub, points, stem)
  for _, r in ipairs(results) do -- a run stopped early left frames, not a summary
    if not r.summary then r.summary = from_frames(r.point) end
    r.status = r.summary and 0 or "no summary"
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
  local nb, means = math.min(10, #v), {}
  if nb < 2 then return #v == 1 and v[1] or 0 / 0, 0 / 0 end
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
    local ws = s.windows
    if #ws == 0 then -- an unfinished run: the counts over windows of its frames
      local t_last = s.track.time[#s.track.time] - s.t_return
      for a = 0, t_last - window, window do ws[#ws + 1] = {a, a + window} end
    end
    for _, w in ipairs(ws) do
      local a, b = w[1], w[2]
      local ni, ni_e = window_mean(s, "light_in", a, b)
      local nh, nh_e = window_mean(s, "heavy_above", a, b)
      local T = w[5] and string.format("%.4g +- %.2g", w[5], w[6]) or "-"
      lines[#lines + 1] = string.format("| %s | %.1f-%.1f | %s | %s | %.1f +- %.1f | %.1f +- %.1f |",
        label(r.point, s), a, b, F(w[3], w[4]), T, ni, ni_e, nh, nh_e)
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
    p_in[#p_in + 1] = string.format("$I%d u 1:2 w l t '%s'", k, label(r.point, s))
    p_up[#p_up + 1] = string.format("$H%d u 1:2 w l t '%s'", k, label(r.point, s))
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
