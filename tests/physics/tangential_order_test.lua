-- SPDX-License-Identifier: GPL-3.0-or-later
-- Oblique impacts (45 degrees, particle-plate and particle-particle, sliding mu = 0.5 and
-- sticking mu = 10, e_n = 0.7, and an elastic sticking one) at non-integer t_n / dt and over
-- ten phases of the impact within a step: the normal restitution, the contact duration, the
-- tangential velocity ratio and the spin after the impact converge at second order in dt,
-- whatever the phase, towards a reference run at dt = t_n/3200 (docs/accuracy.md). And at
-- e_n = 1, friction creates no energy at those phases, 0 to 89 degrees, with and without spin.
local C = require "bilayer.test"
local collide = require "collide"
local tn, R, v, deg = 1e-3, bilayer.paper.radius, 0.5, 45


-- One impact of a on b at dt whose crossing falls at fraction `phase` of a step; returns
-- e_n, t_c / t_n, the tangential velocity ratio and the spin after (times R / v).
local function impact(a, b, e, mu, dt, phase)
  local sim = collide.scene(a, b, {e = e, tn = tn, mu = mu, kt_kn = 2 / 7}, dt)
  local th = math.rad(deg)
  local vn = v * math.cos(th)
  local wait = (20 + phase) * dt -- the overlap turns positive after (20 + phase) steps
  local overlap, rel, nrm, tng, spin
  if b == "plate" then
    local p = sim:particle(sim:add(a, {0.025, 0.025, R + vn * wait}, {v * math.sin(th), 0, -vn}))
    overlap = function() return R - p.z end
    rel = function() return p.velocity end
    nrm, tng = {0, 0, -1}, {1, 0, 0}
    spin = function() return p.spin[2] end
  else
    -- i moves along x; the line of centres makes angle th with x when they touch
    local xj = 0.02 + 2 * R * math.cos(th) + v * wait
    local p = sim:particle(sim:add(a, {0.02, 0.025, 0.01}, {v, 0, 0}))
    local q = sim:particle(sim:add(b, {xj, 0.025 + 2 * R * math.sin(th), 0.01}, {0, 0, 0}))
    overlap = function()
      local dx, dy, dz = q.x - p.x, q.y - p.y, q.z - p.z
      return 2 * R - math.sqrt(dx * dx + dy * dy + dz * dz)
    end
    rel = function()
      local u, w = p.velocity, q.velocity
      return {u[1] - w[1], u[2] - w[2], u[3] - w[3]}
    end
    nrm, tng = {math.cos(th), math.sin(th), 0}, {math.sin(th), -math.cos(th), 0}
    spin = function() return p.spin[3] end
  end
  local function along(u, d) return u[1] * d[1] + u[2] * d[2] + u[3] * d[3] end
  local u0 = rel()
  local t_in, t_out = collide.through(sim, overlap, 1000000)
  local u1 = rel()
  return {-along(u1, nrm) / along(u0, nrm), (t_out - t_in) / tn, along(u1, tng) / along(u0, tng),
          spin() * R / v}
end

local names = {"e_n", "t_c / t_n", "tangential ratio", "spin R / v"}
local divs = {50.37, 100.37, 200.37}
local phases = {}
for k = 0, 9 do phases[#phases + 1] = k / 10 end

local cases = {
  {"light", "plate", 0.7, 0.5}, {"light", "plate", 0.7, 10}, {"heavy", "light", 0.7, 0.5},
  {"heavy", "light", 0.7, 10}, {"light", "plate", 1, 10},
}
for _, case in ipairs(cases) do
  do
    local a, b, e, mu = case[1], case[2], case[3], case[4]
    local ref = impact(a, b, e, mu, tn / 3200, 0.5)
    print(string.format("%s-%s, e_n = %g, mu = %g: e_n %.6f, t_c %.6f t_n, tangential ratio %.6f, spin %.6f",
                        a, b, e, mu, ref[1], ref[2], ref[3], ref[4]))
    local worst = {} -- worst[d][m]: the largest relative error over the phases
    for d, div in ipairs(divs) do
      worst[d] = {0, 0, 0, 0}
      for _, ph in ipairs(phases) do
        local got = impact(a, b, e, mu, tn / div, ph)
        for m = 1, 4 do
          worst[d][m] = math.max(worst[d][m], math.abs(got[m] - ref[m]) / math.abs(ref[m]))
        end
      end
    end
    for m = 1, 4 do
      local order = math.log(worst[1][m] / worst[3][m]) / math.log(divs[3] / divs[1])
      -- (e_n's error at e_n = 1 is at round-off: its order is not measured)
      if not (e == 1 and m == 1) then
        C.check(worst[2][m] <= 2.5e-4, "  %s-%s e_n = %g mu = %g, %s: error at t_n/dt = 100.37 (worst of 10 phases) %.2e",
                a, b, e, mu, names[m], worst[2][m])
        C.check(order >= 1.8, "  %s-%s e_n = %g mu = %g, %s: order %.2f (errors %.2e, %.2e, %.2e at t_n/dt = 50.37, 100.37, 200.37)",
                a, b, e, mu, names[m], order, worst[1][m], worst[2][m], worst[3][m])
      end
    end
  end
end

-- e_n = 1 at t_n/dt = 100.37, ten phases: with friction (mu = 0.5 and 10, 0 to 89 degrees,
-- spin 0 and 300 rad/s) the kinetic energy (rotation included) grows no more than in the
-- frictionless head-on impact, the spring's own discretisation error
local function energy(a, b, mu, deg, w, phase)
  local dt = tn / 100.37
  local sim = collide.scene(a, b, {e = 1, tn = tn, mu = mu, kt_kn = 2 / 7}, dt)
  local th = math.rad(deg)
  local vn = v * math.cos(th)
  local ids
  if b == "plate" then
    ids = {sim:add(a, {0.025, 0.025, R + vn * (20 + phase) * dt}, {v * math.sin(th), 0, -vn})}
  else
    local y, xj = 2 * R * math.sin(th), 0.02 + 2 * R * math.cos(th) + v * (20 + phase) * dt
    ids = {sim:add(a, {0.02, 0.025, 0.01}, {v, 0, 0}), sim:add(b, {xj, 0.025 + y, 0.01}, {0, 0, 0})}
  end
  sim:particle(ids[1]).spin = {0, w, w / 2}
  local function ke()
    local sum = 0
    for _, i in ipairs(ids) do
      local p = sim:particle(i)
      local m, rad, u, s = p.species.mass, p.species.radius, p.velocity, p.spin
      sum = sum + 0.5 * m * (u[1]^2 + u[2]^2 + u[3]^2) + 0.2 * m * rad * rad * (s[1]^2 + s[2]^2 + s[3]^2)
    end
    return sum
  end
  local k0 = ke()
  sim:run{steps = 400}
  return (ke() - k0) / k0
end
for _, ty in ipairs{{"light", "plate"}, {"heavy", "light"}} do
  local frictionless, worst, count = -math.huge, -math.huge, 0
  for k = 0, 9 do frictionless = math.max(frictionless, energy(ty[1], ty[2], 0, 0, 0, k / 10)) end
  for _, mu in ipairs{0.5, 10} do
    for _, deg in ipairs{0, 10, 30, 45, 60, 76, 85, 89} do
      for _, w in ipairs{0, 300} do
        for k = 0, 9 do
          worst, count = math.max(worst, energy(ty[1], ty[2], mu, deg, w, k / 10)), count + 1
        end
      end
    end
  end
  C.check(worst <= math.max(frictionless, 0) * 1.0001 + 1e-12,
          "  %s-%s e_n = 1, t_n/dt = 100.37: largest relative energy change over %d oblique impacts %.3e (frictionless head-on: %.3e)",
          ty[1], ty[2], count, worst, frictionless)
end
C.finish()
