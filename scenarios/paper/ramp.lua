-- paper/ramp.lua: one run of the mixing experiments (claim 7): Gamma held at gamma0 for
-- hold0 s, ramped linearly to gamma1 over ramp s, held for hold1 s, then (back=true) ramped
-- back to gamma0 over ramp s and held for hold2 s, with the mixing order parameter (fraction of
-- light centres below the heavy layer's mean height + R) sampled every 0.01 s. ramp=0 and
-- gamma0 = gamma1 give a constant drive (the mixing-onset map). drop=true returns to gamma0 within
-- one plate period instead of over the ramp. window= s > 0 measures the light layer's F and T_g in consecutive
-- windows of that length over the final hold, and the counts of light centres in the heavy
-- layer (below its mean height + R) and of heavy centres above it (above its mean height + R),
-- sampled every 0.05 s, for claim 7's question of what stays mixed. Leaves summary= for its sweep.
--   bilayer scenario paper/ramp.lua [gamma0=2] [gamma1=3.5] [hold0=1] [ramp=6] [hold1=2]
--     [back=true] [drop=false] [hold2=3] [window=0] [f=50] [c=0.2] [mu=0.5] [seed=1]
--     [output=ramp.h5] [summary=none]
local gamma0 = param("gamma0", 2)
local gamma1 = param("gamma1", 3.5)
local hold0 = param("hold0", 1)
local ramp = param("ramp", 6)
local hold1 = param("hold1", 2)
local back = param("back", true)
local hold2 = param("hold2", 3)
local drop = param("drop", false)
local window = param("window", 0)
local mu = param("mu", bilayer.paper.mu)
local f = param("frequency", 50)
local c = param("coverage", 0.2)
local seed = param("seed", 1)
local summary = param("summary", "none")

local t0 = bilayer.clock()
local sim, heavy, light, plate = bilayer.baseline{coverage = c, gamma = gamma0, frequency = f, seed = seed,
                                                  mu = mu}
bilayer.default_output(sim, "ramp", 0.5)
-- a particle thrown high is physics here, not an error: warn instead of stopping
sim:guards{action = "warn"}
local mixing = sim:observe("mixing", {species = heavy, partner = light, interval = 0.01})
local gammas = {}
local drive = sim:observe(function(s) gammas[#gammas + 1] = {s.time, plate.gamma_now} end,
                          {interval = 0.01})
-- who sits where: light centres below the heavy layer's mean height + R (in or under it), and
-- heavy centres above that height (lifted onto light ones or onto the heavy layer)
local R = bilayer.paper.radius
local track = {time = {}, light_in = {}, heavy_above = {}}
if window > 0 then
  sim:observe(function(s)
    local zh = bilayer.mean_height(s, heavy)
    local _, _, z_l = s:state(light)
    local _, _, z_h = s:state(heavy)
    local n_in, n_above = 0, 0
    for i = 1, #z_l do if z_l[i] < zh + R then n_in = n_in + 1 end end
    for i = 1, #z_h do if z_h[i] > zh + R then n_above = n_above + 1 end end
    local k = #track.time + 1
    track.time[k], track.light_in[k], track.heavy_above[k] = s.time, n_in, n_above
  end, {interval = 0.05})
end
print(string.format("ramp: %d heavy + %d light, f = %g Hz: Gamma %g (%g s), -> %g over %g s, " ..
                    "hold %g s%s", heavy:count(), light:count(), f, gamma0, hold0, gamma1, ramp,
                    hold1, back and string.format(", back %s, hold %g s", drop and "at once" or ("over " .. ramp .. " s"), hold2) or ""))
-- to Gamma g linearly over `ramp` s (at once when ramp = 0), then `hold` s there
local t_ret = 0
local windows = {}
local function measure(hold)
  local t_end = sim.time + hold
  while t_end - sim.time > 0.5 * window do
    local w = math.min(window, t_end - sim.time)
    local v = sim:observe("velocity", {species = light, start = sim.time})
    local t_start = sim.time
    sim:run{time = w}
    local r = v:result()
    windows[#windows + 1] = {t_start - t_ret, sim.time - t_ret, r.F_h, r.F_h_err,
                             r.temperature_mean, r.temperature_err}
  end
  if t_end > sim.time then sim:run{time = t_end - sim.time} end
end
local function go(g, hold, instant)
  if instant then
    -- within one plate period: setting plate.gamma would move the plate by up to (A1 - A0)
    -- at once, into the particles resting on it
    plate:ramp{gamma = g, time = 1 / f}
    sim:run{time = 1 / f}
  elseif ramp > 0 then
    plate:ramp{gamma = g, time = ramp}
    sim:run{time = ramp}
  else
    plate.gamma = g
  end
  if window > 0 and g == gamma0 then
    t_ret = sim.time
    measure(hold)
  else
    sim:run{time = hold}
  end
end
sim:run{time = hold0}
go(gamma1, hold1)
local t_top = sim.time
if back then go(gamma0, hold2, drop) end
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
                           hold1 = hold1, back = back, hold2 = hold2, f = f, c = c, seed = seed,
                           drop = drop, window = window, mu = mu},
             windows = windows, track = track, t_return = t_ret,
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
