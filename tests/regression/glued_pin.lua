-- glued_pin.lua: pins claim 4's glued-lattice numbers (docs/reproduction.md): the light layer's
-- F over the perfect lattice glued to the plate, at mu = 0 and mu = 0.5, against the 6 s runs
-- of paper/glued.lua (docs/reproduction/glued.md). A shorter independent run (seed 3, 2 s
-- measured after 0.3 s) must agree within 4 standard errors of the difference; the short run's
-- error is the larger of its own block error and the long run's scaled by sqrt(6 s / 2 s).
-- Between the two, F moves by 0.17: this test sees the friction dependence the verdict rests on.
local C = require "check"
local long = {[0] = {F = 2.852, F_err = 0.010}, [0.5] = {F = 3.018, F_err = 0.011}}
local measured, settle = 2, 0.3
for _, mu in ipairs{0, 0.5} do
  local sim, heavy, light = bilayer.baseline{c = 0.2, mu = mu, seed = 3}
  heavy:glue()
  local v = sim:observe("velocity", {species = light, start = settle})
  sim:run{time = settle + measured}
  local r, l = v:result(), long[mu]
  local F_err = math.max(r.F_h_err, l.F_err * math.sqrt(6 / measured))
  local d = math.abs(r.F_h - l.F) / math.sqrt(F_err^2 + l.F_err^2)
  C.check(d <= 4, "glued lattice, mu = %g: light F = %.4f +- %.4f (block error %.4f), long run " ..
          "%.3f +- %.3f: %.2f sigma (limit 4)", mu, r.F_h, F_err, r.F_h_err, l.F, l.F_err, d)
end
C.finish()
