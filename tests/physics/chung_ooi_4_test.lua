-- SPDX-License-Identifier: GPL-3.0-or-later
-- Chung & Ooi's test 4: oblique impact of a sphere (R = 2.5 mm) on the rigid plane at a
-- constant 3.9 m/s from 5 to 85 degrees, mu = 0.092, e = 0.98, aluminium oxide and aluminium
-- alloy: tangential restitution v_t'/v_t, rebound angle of the contact point, final spin.
local C = require "bilayer.test"
local CO = require "chung_ooi"
local run = require "chung_ooi_oblique"

-- The analytic limits themselves, elastic (e = 1: no dashpot, so F_n never pulls), aluminium
-- oxide, mu = 0.092, dt = t_c / 100. Gross sliding (tan theta >= 7/2 mu (1 + e) = 0.644, above
-- 32.8 degrees): J_t = mu J_n for any law, so e_t = 1 - mu (1 + e) / tan theta (Walton); the
-- kernel caps the spring every step, and e_t follows the normal impulse: (pi dt / t_c)^2.
-- Sticking, linear law: with k_t = 2/7 k_n the tangential oscillation (mobility 1/m + R^2/I =
-- 7/(2m)) has the normal one's period, F_t / F_n = (k_t / k_n) u0 / v_n stays below mu when
-- tan theta <= 7/2 mu = 0.322 (below 17.8 degrees), and the contact point's velocity reverses
-- exactly: e_t = 3/7 (Thornton et al. 2011). That holds for the lever arm R; the kernel's is
-- R - xi, which detunes the two periods by up to xi_max / R (3e-3 here): tolerance 2 xi_max / R
-- (the simulator agrees with the law's own solution within 3e-6 there).
do
  local p = CO.pair({mat = "al_oxide", R = 0.0025})
  for _, deg in ipairs{40, 50, 60, 70, 80} do
    local th = math.rad(deg)
    local o = {vn = 3.9 * math.cos(th), vt = 3.9 * math.sin(th), mu = 0.092, per = 100}
    local _, tc = CO.hertz_analytic(p, o.vn)
    o.t_est = tc
    for _, kind in ipairs{"hertz", "linear"} do
      local law = CO.law(kind, p, {e = 1, mu = 0.092, tn = tc})
      local s = CO.impact(p, law, o)
      C.near(s.vt1 / o.vt, 1 - 0.092 * (1 + s.e) / math.tan(th), {abs = (math.pi / 100) ^ 2},
             string.format("e = 1, %s, %d degrees, sliding: e_t against Walton's 1 - mu (1 + e) / tan theta", kind, deg))
    end
  end
  for _, deg in ipairs{2, 5, 10, 15} do
    local th = math.rad(deg)
    local o = {vn = 3.9 * math.cos(th), vt = 3.9 * math.sin(th), mu = 0.092, per = 100}
    local _, tc = CO.hertz_analytic(p, o.vn)
    o.t_est = tc
    local s = CO.impact(p, CO.law("linear", p, {e = 1, mu = 0.092, tn = tc}), o)
    local tol = 2 * (o.vn * tc / math.pi) / 0.0025 -- the oscillator's delta_max = v t_n / pi
    C.near(s.vt1 / o.vt, 3 / 7, {abs = tol},
           string.format("e = 1, linear, %d degrees, sticking: e_t against 3/7", deg))
    C.near(s.u / o.vt, -1, {abs = tol},
           string.format("e = 1, linear, %d degrees, sticking: the contact point's slip reverses", deg))
  end
end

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
