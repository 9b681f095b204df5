-- The time-step limit dt <= t_n/10: a dt of exactly t_n/10 as the user writes it runs, whatever
-- the rounding of the t_n the engine recovers from the law's coefficients (tn = 1e-4 with dt =
-- 1e-5 was refused as "dt = 1e-05 s is larger than t_n/10 = 1e-05 s"), and a dt a little above
-- it is refused with the limit named.
local C = require "bilayer.test"

local function try(tn, dt, e, mass)
  local sim = bilayer.new{dt = dt, box = {0.02, 0.02}}
  local a = sim:species{name = "a", mass = mass, radius = 1e-3}
  sim:contact(a, a, {e = e, tn = tn})
  sim:contact(a, "plate", {e = e, tn = tn})
  sim:add(a, {0.01, 0.01, 0.005})
  return pcall(sim.run, sim, {steps = 2})
end

for _, tn in ipairs{1e-3, 1e-4, 3e-4, 7e-5, 2.5e-4, 1.1e-3} do
  for _, e in ipairs{0.3, 0.9, 1} do
    for _, mass in ipairs{1e-6, 4e-6, 4.2e-6, 3e-5} do
      local ok, err = try(tn, tn / 10, e, mass)
      C.check(ok, "tn = %g, e = %g, m = %g: dt = tn/10 runs (%s)", tn, e, mass, tostring(err))
      local ok2, err2 = try(tn, tn / 10 * 1.001, e, mass)
      C.check(not ok2 and tostring(err2):find("larger than t_n/10", 1, true) ~= nil,
              "tn = %g, e = %g, m = %g: dt = 1.001 tn/10 refused (%s)", tn, e, mass, tostring(err2))
    end
  end
end
