-- SPDX-License-Identifier: GPL-3.0-or-later
-- The linear law's coefficients matched to the step (match_dt, the default; docs/accuracy.md):
-- head-on collisions (heavy-heavy e_n = 0.5, heavy-light and light-plate 0.7) at t_n/dt = 100
-- and 100.37, each the worst of ten phases of the contact start within a step, rebound within
-- 1e-4 of the stated e_n, converging at second order; the stated coefficients (match_dt =
-- false) are the variant that does not; sim:law reports the stated law either way.
local C = require "bilayer.test"
local collide = require "collide"
local tn, R, v = 1e-3, bilayer.paper.radius, 0.5

local function worst(a, b, e, div, match)
  local dt, we = tn / div, 0
  for k = 0, 9 do
    local sim = collide.scene(a, b, {e = e, tn = tn, mu = 0.5, match_dt = match}, dt)
    local gap = (20 + k / 10) * v * dt
    local overlap, vrel
    if b == "plate" then
      local p = sim:particle(sim:add(a, {0.025, 0.025, R + gap}, {0, 0, -v}))
      overlap, vrel = function() return R - p.z end, function() return -p.vz end
    else
      local p = sim:particle(sim:add(a, {0.02, 0.025, 0.01}, {v / 2, 0, 0}))
      local q = sim:particle(sim:add(b, {0.02 + 2 * R + gap, 0.025, 0.01}, {-v / 2, 0, 0}))
      overlap, vrel = function() return 2 * R - (q.x - p.x) end, function() return p.vx - q.vx end
    end
    collide.through(sim, overlap, 100000)
    we = math.max(we, math.abs(-vrel() / v - e) / e)
  end
  return we
end

for _, ty in ipairs{{"heavy", "heavy", 0.5}, {"heavy", "light", 0.7}, {"light", "plate", 0.7}} do
  local a, b, e = ty[1], ty[2], ty[3]
  for _, div in ipairs{100, 100.37} do
    local matched = worst(a, b, e, div)
    C.check(matched <= 1e-4, "%s-%s e_n = %g, t_n/dt = %g: restitution error %.2e (worst of 10 phases)",
            a, b, e, div, matched)
    local stated = worst(a, b, e, div, false)
    C.check(stated > 1e-4, "%s-%s e_n = %g, t_n/dt = %g: with the stated coefficients %.2e", a, b, e, div, stated)
  end
  local e1, e2 = worst(a, b, e, 50.37), worst(a, b, e, 200.37)
  local order = math.log(e1 / e2) / math.log(4)
  C.check(order >= 1.8, "%s-%s: order %.2f (errors %.2e, %.2e at t_n/dt = 50.37, 200.37)", a, b, order, e1, e2)
end

-- what is reported is the stated law, whichever coefficients the kernel uses
local sim = collide.scene("heavy", "heavy", {e = 0.5, tn = tn}, tn / 20)
local l = sim:law("heavy", "heavy")
C.close(l.e_n, 0.5, 1e-12, "sim:law's e_n is the stated one")
C.close(l.tn, tn, 1e-12, "sim:law's tn is the stated one")
C.check(l.match_dt == true, "match_dt is on by default")
local m = 92.5e-6 / 2 -- heavy-heavy reduced mass (bilayer.paper)
C.close(l.kn, m * (math.pi ^ 2 + math.log(0.5) ^ 2) / tn ^ 2, 1e-9, "sim:law's kn is the stated one")
C.finish()
