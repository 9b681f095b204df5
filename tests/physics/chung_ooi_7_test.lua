-- SPDX-License-Identifier: GPL-3.0-or-later
-- Chung & Ooi's test 7: two identical spheres (R = 0.1 m) closing at 0.4 m/s (0.2 m/s each),
-- both spinning at w0 in the same sense, so that their surfaces slide past each other at
-- 2 R w0; mu = 0.4, e = 0.5, aluminium alloy and copper: the final tangential velocity of the
-- first sphere's centre and its final spin against w0.
local run = require "chung_ooi_oblique"
local R = 0.1
local points = {}
for _, w in ipairs{0.5, 1, 2, 3, 4, 5, 6, 8, 10, 12, 15, 20, 25} do
  points[#points + 1] = {x = w, vn = 0.4, v2n = 0.2, vt = 0, w1 = w, w2 = w}
end
run{number = 7, e = 0.5, mu = 0.4, points = points, xlabel = "initial spin w0 (rad/s)",
    cases = {{name = "al_alloy", b1 = {mat = "al_alloy", R = R}, b2 = {mat = "al_alloy", R = R}},
             {name = "copper", b1 = {mat = "copper", R = R}, b2 = {mat = "copper", R = R}}},
    quantities = {
      {name = "final tangential velocity of the centre (m/s)", of = function(r) return r.vt1 end},
      {name = "final spin (rad/s)", of = function(r) return r.w1 end},
    }}
