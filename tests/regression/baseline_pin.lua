-- baseline_pin.lua: pins the baseline's light-layer F and T_g to the long run's values
-- (docs/reproduction.md: paper/baseline.lua, seeds 1 and 2, 6 s measured each, 16-block errors).
-- A shorter independent run (seed 3, 2 s measured after 0.5 s: the transient has levelled by
-- 0.3 s, docs/reproduction/transient.png) must agree within 4 standard errors of the
-- difference. The short run's error is the larger of its own block error and the long run's
-- per-seed error scaled by sqrt(6 s / 2 s) (16 blocks of 0.125 s are barely longer than T_g's
-- correlation time, so its own estimate may be low).
local C = require "check"
local long = {F = 3.0690, F_err = 0.0070, T = 8.025e-8, T_err = 3.2e-10,
              F_seed_err = 0.0099, T_seed_err = 4.5e-10, measured = 6}
local measured, transient = 2, 0.5
local sim, heavy, light = bilayer.baseline{c = 0.2, seed = 3}
local v = sim:observe("velocity", {species = light, start = transient})
sim:run{time = transient + measured}
local r = v:result()
local scale = math.sqrt(long.measured / measured)
local F_err = math.max(r.F_h_err, long.F_seed_err * scale)
local T_err = math.max(r.temperature_err, long.T_seed_err * scale)
local dF = math.abs(r.F_h - long.F) / math.sqrt(F_err^2 + long.F_err^2)
local dT = math.abs(r.temperature_mean - long.T) / math.sqrt(T_err^2 + long.T_err^2)
C.check(dF <= 4, "light F = %.4f +- %.4f (block error %.4f), long run %.4f +- %.4f: %.2f sigma (limit 4)",
        r.F_h, F_err, r.F_h_err, long.F, long.F_err, dF)
C.check(dT <= 4, "light T_g = %.4e +- %.2e J (block error %.2e), long run %.4e +- %.2e: %.2f sigma (limit 4)",
        r.temperature_mean, T_err, r.temperature_err, long.T, long.T_err, dT)
C.finish()
