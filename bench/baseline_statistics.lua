-- baseline_statistics.lua: the baseline's light-layer F and T_g (with block errors) at a
-- given dt, for the accuracy benchmark's comparison against a small-dt reference.
--   bilayer scenario bench/baseline_statistics.lua div=100 time=8 [c=0.2] [seed=1]
local div, time = param("div", 100), param("time", 8)
local c, seed = param("c", 0.2), param("seed", 1)
local transient = param("transient", 2)
local sim, heavy, light = bilayer.baseline{dt = 1e-3 / div, c = c, seed = seed}
local v = sim:observe("velocity", {species = light, start = transient})
local h = sim:observe("velocity", {species = heavy, start = transient})
local t0 = bilayer.clock()
sim:run{time = time, progress = false}
local r, q = v:result(), h:result()
print(string.format("STATISTICS %d %.4f %.4f %.5g %.3g %.4f %.4f %.1f", div, r.F_h, r.F_h_err,
                    r.temperature_mean, r.temperature_err, q.F_h, q.F_h_err, bilayer.clock() - t0))
