-- SPDX-License-Identifier: GPL-3.0-or-later
-- Chung & Ooi's test 3: normal impact of a sphere (R = 2.5 mm, 3.9 m/s) on the rigid plane with
-- the restitution asked for from 0.1 to 1, aluminium oxide and cast iron. The rebound restitution
-- against the law's own (its continuous solution, reference integration): for the linear law
-- that is the e asked for; Hertz-Mindlin's Tsuji damping gives another (docs/contact_laws.md),
-- printed beside it.
local C = require "bilayer.test"
local CO = require "chung_ooi"
local v = 3.9
local worst, worst_asked = 0, 0
for _, mat in ipairs{"al_oxide", "cast_iron"} do
  local p = CO.pair({mat = mat, R = 0.0025})
  local _, tc = CO.hertz_analytic(p, v)
  for _, kind in ipairs{"hertz", "linear"} do
    local rows = {}
    for k = 1, 10 do
      local e = k / 10
      local law, f = CO.law(kind, p, {e = e, tn = tc})
      local ref = CO.reference(p, f, {vn = v, t_est = tc})
      local e_ref = ref.vn / v
      local sim = CO.impact(p, law, {vn = v, t_est = tc, per = 100})
      rows[#rows + 1] = {e, sim.e, e_ref}
      if kind == "linear" then
        C.close(e_ref, e, 1e-4, string.format("%s linear e = %.1f: the reference restitutes e", mat, e))
        worst_asked = math.max(worst_asked, math.abs(sim.e - e))
      end
      -- dt = t_c / 100. linear: second order with the edge correction, (pi dt / t_c)^2 = 9.9e-4.
      -- hertz: Tsuji's dashpot rises as xi^(1/4) from the contact's start, so the first step's
      -- impulse error depends on where in the step the contact starts (about order 1.25,
      -- 8.2e-4 at worst here); hertz_test.lua's tolerance, 2e-3
      local tol = kind == "linear" and (math.pi / 100) ^ 2 or 2e-3
      C.near(sim.e, e_ref, {abs = tol},
             string.format("test 3, %s, %s, e asked %.1f: rebound restitution against the law's", mat, kind, e))
      worst = math.max(worst, math.abs(sim.e - e_ref))
    end
    CO.save(string.format("co3_%s_%s", mat, kind), "e asked, bilayer's, the law's (reference)", rows)
  end
end
print(string.format("test 3: worst deviation %.2e from the law's restitution; linear: %.2e from the e asked",
                    worst, worst_asked))
C.finish()
