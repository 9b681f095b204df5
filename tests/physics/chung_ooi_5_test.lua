-- SPDX-License-Identifier: GPL-3.0-or-later
-- Chung & Ooi's test 5: oblique impact of a sphere (R = 2.5 mm, aluminium oxide) on the rigid
-- plane at a constant normal speed of 5 m/s and tangential speeds from 0.1 to 10 mu v_n,
-- mu = 0.3, e = 0.98: the recoil slip of the contact point and the final spin, both over
-- mu v_n, against the normalised incident slip v_t / (mu v_n) (Maw, Barber & Fawcett's axes).
local run = require "chung_ooi_oblique"
local mu, vn = 0.3, 5
local points = {}
for _, psi in ipairs{0.1, 0.25, 0.5, 1, 1.5, 2, 2.5, 3, 4, 5, 6, 7, 8, 10} do
  points[#points + 1] = {x = psi, vn = vn, vt = psi * mu * vn}
end
run{number = 5, e = 0.98, mu = mu, points = points, xlabel = "v_t / (mu v_n)",
    cases = {{name = "al_oxide", b1 = {mat = "al_oxide", R = 0.0025}}},
    quantities = {
      {name = "recoil slip u' / (mu v_n)", of = function(r) return r.u / (mu * vn) end},
      {name = "final spin R w' / (mu v_n)", of = function(r) return 0.0025 * r.w1 / (mu * vn) end},
    }}
