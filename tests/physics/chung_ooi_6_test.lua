-- SPDX-License-Identifier: GPL-3.0-or-later
-- Chung & Ooi's test 6: impact of a spinning sphere (R = 0.1 m) on the rigid plane at a constant
-- normal speed of 0.2 m/s, no tangential velocity of its centre, spins giving a contact-point
-- slip u0 = R w from 0.1 to 7 v_n; mu = 0.4, e = 0.5, aluminium alloy and nylon: the
-- tangential restitution of the contact point beta = -u'/u0 and the tangent of the recoil angle
-- u' / v_n' against the tangent of the incident angle u0 / v_n.
local run = require "chung_ooi_oblique"
local vn, R = 0.2, 0.1
local points = {}
for _, t in ipairs{0.1, 0.25, 0.5, 0.75, 1, 1.25, 1.5, 2, 2.5, 3, 4, 5, 6, 7} do
  points[#points + 1] = {x = t, vn = vn, vt = 0, w1 = t * vn / R}
end
run{number = 6, e = 0.5, mu = 0.4, points = points, xlabel = "tangent of the incident angle u0 / v_n",
    cases = {{name = "al_alloy", b1 = {mat = "al_alloy", R = R}}, {name = "nylon", b1 = {mat = "nylon", R = R}}},
    quantities = {
      {name = "beta = -u'/u0", of = function(r, pt) return -r.u / (R * pt.w1) end},
      {name = "tangent of the recoil angle u'/v_n'", of = function(r) return r.u / r.vn end},
    }}
