-- SPDX-License-Identifier: GPL-3.0-or-later
-- Chung & Ooi's test 4: oblique impact of a sphere (R = 2.5 mm) on the rigid plane at a
-- constant 3.9 m/s from 5 to 85 degrees, mu = 0.092, e = 0.98, aluminium oxide and aluminium
-- alloy: tangential restitution v_t'/v_t, rebound angle of the contact point, final spin.
local run = require "chung_ooi_oblique"
local points = {}
for deg = 5, 85, 5 do
  local th = math.rad(deg)
  points[#points + 1] = {x = deg, vn = 3.9 * math.cos(th), vt = 3.9 * math.sin(th)}
end
run{number = 4, e = 0.98, mu = 0.092, points = points, xlabel = "incident angle (degrees)",
    cases = {{name = "al_oxide", b1 = {mat = "al_oxide", R = 0.0025}},
             {name = "al_alloy", b1 = {mat = "al_alloy", R = 0.0025}}},
    quantities = {
      {name = "tangential restitution", of = function(r, pt) return r.vt1 / pt.vt end},
      {name = "rebound angle (degrees)", of = function(r) return math.deg(math.atan(r.u, r.vn)) end},
      {name = "final spin (rad/s)", of = function(r) return r.w1 end},
    }}
