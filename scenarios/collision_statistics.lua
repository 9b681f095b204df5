-- collision_statistics.lua: the baseline with the collision observers (claims 8-10): collisions
-- of the light particles by partner, the number of light-heavy collisions between two
-- light-light ones, P(z) with its predicted exponential tail, trajectories of three light
-- particles with their collision points, and the velocity correlations. Writes
-- collision_statistics.h5; `bilayer plot collision_statistics.h5` draws the figures.
--   bilayer scenario collision_statistics.lua [c=0.2] [time=6] [transient=2] [seed=1]
local c = param("coverage", 0.2)
local time = param("time", 6)
local transient = math.min(param("transient", 2), time / 2)
local seed = param("seed", 1)

local sim, heavy, light = bilayer.baseline{coverage = c, seed = seed}
bilayer.default_output(sim, "collision_statistics", 0.1)
local start = sim.time + transient
local col = sim:observe("collisions", {species = light, start = start})
local fc = sim:observe("first_collision", {species = light, partner = heavy, start = start})
local first_light = heavy:count() + 1
sim:observe("trajectory", {particles = {first_light, first_light + 1, first_light + 2},
                           every = 10, start = start})
local corr = sim:observe("correlation", {species = light, start = start, interval = 0.02})
local vel = sim:observe("velocity", {species = light, start = start})
print(string.format("collision statistics: %d heavy + %d light (c = %.2f), %g s (%g s transient)",
                    heavy:count(), light:count(), c, time, transient))
sim:run{time = time}
local r, f, cr, v = col:result(), fc:result(), corr:result(), vel:result()
print(string.format("  light collisions per particle per second: with heavy %.1f, light %.1f, plate %.1f",
                    r.rate[1], r.rate[2], r.rate[3]))
print(string.format("  light-heavy collisions between two light-light ones: mean %.2f", r.between_mean))
print(string.format("  P(z) tail slopes (units <vx^2>): light-light %.3f +- %.3f (predicted %.3f), " ..
                    "light-heavy %.3f +- %.3f (predicted %.3f)", f.slope_same_h, f.slope_same_h_err,
                    f.beta_same, f.slope_other_h, f.slope_other_h_err, f.beta_other))
print(string.format("  C_par, C_perp at the first bin (r = %.1f mm): %.3f +- %.3f, %.3f +- %.3f; light F = %.3f +- %.3f",
                    cr.r[1] * 1e3, cr.C_par[1], cr.C_par_err[1], cr.C_perp[1], cr.C_perp_err[1], v.F_h, v.F_h_err))
