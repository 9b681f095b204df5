-- mixing.lua: Gamma ramped from 2 past 2.5 (claim 7). Prints, at intervals, Gamma, the mean
-- heights of the two species and the mixing order parameter (the fraction of light centres
-- below the heavy layer's mean height plus R).
--   bilayer scenario mixing.lua [c=0.2] [gamma_start=2] [gamma_end=3] [time=20] [every=0.5]
local c = param("coverage", 0.2)
local g0 = param("gamma_start", 2)
local g1 = param("gamma_end", 3)
local f = param("frequency", 50)
local time = param("time", 20)       -- seconds of the whole run: `settle`, then the ramp
local settle = param("settle", 1)    -- seconds at gamma_start first
local every = param("every", 0.5)    -- seconds between printed lines
local seed = param("seed", 1)

local sim, heavy, light, plate = bilayer.baseline{coverage = c, gamma = g0, frequency = f, seed = seed}
bilayer.default_output(sim, "mixing")
settle = math.min(settle, time / 2)
print(string.format("mixing: %d heavy + %d light, Gamma %.2f for %g s, then -> %.2f over %g s " ..
                    "at f = %g Hz", heavy:count(), light:count(), g0, settle, g1, time - settle, f))
local mixing = sim:observe("mixing", {species = heavy, partner = light, interval = 0.01})
sim:run{time = settle}
plate:ramp{gamma = g1, time = time - settle}
local function line() -- the mixing observer's latest sample
  local r = mixing:result()
  local k = #r.time
  print(string.format("  t = %6.2f s  Gamma = %.3f  <z> heavy %.3f mm, light %.3f mm  mixing %.3f",
                      r.time[k], plate.gamma_now, r.height_bottom[k] * 1e3, r.height_top[k] * 1e3,
                      r.mixing[k]))
end
sim:run{steps = 1}
line()
sim:run{time = time - settle, interval = math.min(every, time - settle), callback = line}
