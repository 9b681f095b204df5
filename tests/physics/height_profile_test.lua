-- height_profile_test.lua: the height_profile observer against a placed configuration whose
-- profile is known exactly: without gravity two species glide at fixed heights with fixed
-- horizontal velocities, so the density in their bins is N / (lx ly dz) and the temperature
-- m v^2 / 2; every other bin is empty.
local T = require "bilayer.test"
local lx, ly = 0.03, 0.03
local sim = bilayer.new{dt = 1e-5, box = {lx, ly}, gravity = 0, seed = 1}
local a = sim:species{name = "a", mass = 2e-5, radius = 1e-3}
local b = sim:species{name = "b", mass = 5e-5, radius = 1e-3}
for _, pair in ipairs{{a, a}, {a, b}, {b, b}, {a, "plate"}, {b, "plate"}} do
  sim:contact(pair[1], pair[2], {e = 0.7, tn = 1e-3})
end
sim:plate{}                                                  -- fixed at z = 0
local va, vb = 0.1, 0.25
for k = 0, 4 do sim:add(a, {0.002 + 0.005 * k, 0.005, 0.0021}, {va, 0, 0}) end  -- bin [2, 2.5) mm
for k = 0, 2 do sim:add(b, {0.004 + 0.008 * k, 0.02, 0.0063}, {0, vb, 0}) end   -- bin [6, 6.5) mm
local prof = sim:observe("height_profile", {bins = 20, zmax = 0.01, interval = 1e-4})
sim:run{steps = 500}
local r = prof:result()
local dz = 0.01 / 20
T.near(r.z[1], dz / 2, 1e-12, "first bin centre (m)")
T.near(r.density_a[5], 5 / (lx * ly * dz), 1e-12, "density of a in its bin (per m^3)")
T.near(r.density_b[13], 3 / (lx * ly * dz), 1e-12, "density of b in its bin (per m^3)")
T.near(r.temperature_a[5], 0.5 * 2e-5 * va * va, 1e-9, "temperature of a (J)")
T.near(r.temperature_b[13], 0.5 * 5e-5 * vb * vb, 1e-9, "temperature of b (J)")
local others = 0
for k = 1, 20 do
  if k ~= 5 then others = others + r.density_a[k] end
  if k ~= 13 then others = others + r.density_b[k] end
end
T.check(others == 0, "no particle elsewhere (sum of the other bins: %g)", others)
T.check(r.temperature_a[1] ~= r.temperature_a[1], "an empty bin has no temperature (NaN)")
T.check(r.samples == 51, "samples: %d (every 1e-4 s over 500 steps, both ends)", r.samples)
-- unknown and out-of-range options are refused from the declarations
local ok, err = pcall(sim.observe, sim, "height_profile", {bins = 0})
T.check(not ok and err:find("bins must be in %[1, 100000%]"), "bins = 0 refused: %s", tostring(err))
ok, err = pcall(sim.observe, sim, "height_profile", {bnis = 3})
T.check(not ok and err:find("its options: interval, every, start, bins, zmax"), "a typo names the options: %s", tostring(err))
T.finish()
