-- agree.lua: bilayer's half of compare.sh's agreement check: from the same settled state, the
-- light layer's F and T_g over `time` seconds, sampled every 1.3 ms like the LAMMPS deck.
local c, mu, time = param("c", 0.2), param("mu", 0.5), param("time", 4)
local glued = param("glued", false)
local sim, heavy, light = bilayer.baseline{c = c, mu = mu}
sim:run{time = 1, progress = false}
if glued then heavy:glue() end
local v = sim:observe("velocity", {species = light, interval = 1.3e-3, start = sim.time})
sim:run{time = time, progress = false}
local r = v:result()
print(string.format("bilayer light layer: F = %.4f +- %.4f, T_g = %.5g +- %.2g J (%d samples)",
                    r.F_h, r.F_h_err, r.temperature_mean, r.temperature_err, r.samples))
print(string.format("AGREE bilayer %.6g %.6g %.6g %.6g", r.F_h, r.F_h_err, r.temperature_mean, r.temperature_err))
