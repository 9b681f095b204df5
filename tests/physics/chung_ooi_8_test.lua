-- SPDX-License-Identifier: GPL-3.0-or-later
-- Chung & Ooi's test 8: two spheres of different size and material, an aluminium-alloy sphere
-- (R = 0.1 m) moving at 0.2 m/s onto a magnesium-alloy one (R = 0.05 m) at rest, with a
-- tangential velocity from 0.1 to 8 times the normal one; mu = 0.4, e = 0.5: the tangential
-- restitution of the contact point beta = -u'/u0 and the tangent of the recoil angle u'/v_n'
-- against the tangent of the incident angle v_t / v_n.
local run = require "chung_ooi_oblique"
local vn = 0.2
local points = {}
for _, t in ipairs{0.1, 0.25, 0.5, 0.75, 1, 1.25, 1.5, 2, 2.5, 3, 4, 5, 6, 8} do
  points[#points + 1] = {x = t, vn = vn, vt = t * vn}
end
run{number = 8, e = 0.5, mu = 0.4, points = points, xlabel = "tangent of the incident angle v_t / v_n",
    cases = {{name = "al_mg", b1 = {mat = "al_alloy", R = 0.1}, b2 = {mat = "mg_alloy", R = 0.05}}},
    quantities = {
      {name = "beta = -u'/u0", of = function(r, pt) return -r.u / pt.vt end},
      {name = "tangent of the recoil angle u'/v_n'", of = function(r) return r.u / r.vn end},
    }}
