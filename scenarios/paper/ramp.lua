-- paper/ramp.lua: one run of the mixing experiments (claim 7): Gamma held at gamma0 for
-- hold0 s, ramped linearly to gamma1 over ramp s, held for hold1 s, then (back=true) ramped
-- back to gamma0 over ramp s and held for hold2 s, with the mixing order parameter (fraction of
-- light centres below the heavy layer's mean height + R) sampled every 0.01 s. ramp=0 and
-- gamma0 = gamma1 give a constant drive (the mixing-onset map). Leaves summary= for its sweep.
--   bilayer scenario paper/ramp.lua [gamma0=2] [gamma1=3.5] [hold0=1] [ramp=6] [hold1=2]
--     [back=true] [hold2=3] [f=50] [c=0.2] [seed=1] [output=ramp.h5] [summary=none]
local gamma0 = param("gamma0", 2)
local gamma1 = param("gamma1", 3.5)
local hold0 = param("hold0", 1)
local ramp = param("ramp", 6)
local hold1 = param("hold1", 2)
local back = param("back", true)
local hold2 = param("hold2", 3)
local f = param("frequency", 50)
local c = param("coverage", 0.2)
local seed = param("seed", 1)
local summary = param("summary", "none")

local t0 = bilayer.clock()
local sim, heavy, light, plate = bilayer.baseline{coverage = c, gamma = gamma0, frequency = f, seed = seed}
bilayer.default_output(sim, "ramp", 0.5)
-- a particle thrown high is physics here, not an error: warn instead of stopping
sim:guards{action = "warn"}
local mixing = sim:observe("mixing", {species = heavy, partner = light, interval = 0.01})
local gammas = {}
local drive = sim:observe(function(s) gammas[#gammas + 1] = {s.time, plate.gamma_now} end,
                          {interval = 0.01})
print(string.format("ramp: %d heavy + %d light, f = %g Hz: Gamma %g (%g s), -> %g over %g s, " ..
                    "hold %g s%s", heavy:count(), light:count(), f, gamma0, hold0, gamma1, ramp,
                    hold1, back and string.format(", back over %g s, hold %g s", ramp, hold2) or ""))
-- to Gamma g linearly over `ramp` s (at once when ramp = 0), then `hold` s there
local function go(g, hold)
  if ramp > 0 then
    plate:ramp{gamma = g, time = ramp}
    sim:run{time = ramp}
  else
    plate.gamma = g
  end
  sim:run{time = hold}
end
sim:run{time = hold0}
go(gamma1, hold1)
local t_top = sim.time
if back then go(gamma0, hold2) end
local r = mixing:result()
local function mean_between(a, b)
  local sum, n = 0, 0
  for k = 1, #r.time do
    if r.time[k] >= a and r.time[k] <= b then sum, n = sum + r.mixing[k], n + 1 end
  end
  return n > 0 and sum / n or 0 / 0
end
local g_t, g_v = {}, {}
for k, v in ipairs(gammas) do g_t[k], g_v[k] = v[1], v[2] end
local out = {parameters = {gamma0 = gamma0, gamma1 = gamma1, hold0 = hold0, ramp = ramp,
                           hold1 = hold1, back = back, hold2 = hold2, f = f, c = c, seed = seed},
             time = r.time, mixing = r.mixing, height_bottom = r.height_bottom,
             height_top = r.height_top, gamma_time = g_t, gamma = g_v,
             mixing_start = mean_between(0, math.min(hold0, 0.5)),
             mixing_top = mean_between(t_top - math.min(hold1, 0.5), t_top),
             mixing_end = mean_between(sim.time - 0.5, sim.time),
             guard_warnings = sim:guards().warnings, wall = bilayer.clock() - t0}
print(string.format("  mixing: %.3f at the start, %.3f at the top (Gamma %g), %.3f at the end " ..
                    "(%g s simulated, %.0f s of wall time)", out.mixing_start, out.mixing_top,
                    gamma1, out.mixing_end, sim.time, out.wall))
bilayer.summary(out) -- for bilayer.sweep (the file BILAYER_SUMMARY names)
if summary ~= "none" then bilayer.save_table(summary, out) end
