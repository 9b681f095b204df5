-- Oblique impacts (45 degrees, particle-plate and particle-particle, sliding mu = 0.5 and
-- sticking mu = 10) at non-integer t_n / dt and over ten phases of the impact within a step:
-- the normal restitution, the contact duration, the tangential velocity ratio and the spin
-- after the impact converge at second order in dt, whatever the phase, towards a reference
-- run at dt = t_n/3200.
local C = require "bilayer.test"
local collide = require "collide"
local tn, R, v, deg = 1e-3, bilayer.paper.radius, 0.5, 45


-- One impact of a on b at dt whose crossing falls at fraction `phase` of a step; returns
-- e_n, t_c / t_n, the tangential velocity ratio and the spin after (times R / v).
local function impact(a, b, mu, dt, phase)
  local sim = collide.scene(a, b, {e = 0.7, tn = tn, mu = mu, kt_kn = 2 / 7}, dt)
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

for _, case in ipairs{{"light", "plate"}, {"heavy", "light"}} do
  for _, mu in ipairs{0.5, 10} do
    local a, b = case[1], case[2]
    local ref = impact(a, b, mu, tn / 3200, 0.5)
    print(string.format("%s-%s, mu = %g: e_n %.6f, t_c %.6f t_n, tangential ratio %.6f, spin %.6f",
                        a, b, mu, ref[1], ref[2], ref[3], ref[4]))
    local worst = {} -- worst[d][m]: the largest relative error over the phases
    for d, div in ipairs(divs) do
      worst[d] = {0, 0, 0, 0}
      for _, ph in ipairs(phases) do
        local got = impact(a, b, mu, tn / div, ph)
        for m = 1, 4 do
          worst[d][m] = math.max(worst[d][m], math.abs(got[m] - ref[m]) / math.abs(ref[m]))
        end
      end
    end
    for m = 1, 4 do
      local order = math.log(worst[1][m] / worst[3][m]) / math.log(divs[3] / divs[1])
      C.check(worst[2][m] <= 1e-3, "  %s-%s mu = %g, %s: error at t_n/dt = 100.37 (worst of 10 phases) %.2e",
              a, b, mu, names[m], worst[2][m])
      C.check(order > 1.7, "  %s-%s mu = %g, %s: order %.2f (errors %.2e, %.2e, %.2e at t_n/dt = 50.37, 100.37, 200.37)",
              a, b, mu, names[m], order, worst[1][m], worst[2][m], worst[3][m])
    end
  end
end
C.finish()
