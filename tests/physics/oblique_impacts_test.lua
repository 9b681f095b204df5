-- Oblique impacts from 0 to 89 degrees with friction, particle-particle and particle-plate:
-- kinetic energy (rotation included) is never created; in particle-particle impacts linear
-- momentum, and angular momentum about the contact point, are conserved.
local C = require "bilayer.test"
local collide = require "collide"
local tn, R = 1e-3, bilayer.paper.radius

local function cross(a, b)
  return {a[2] * b[3] - a[3] * b[2], a[3] * b[1] - a[1] * b[3], a[1] * b[2] - a[2] * b[1]}
end

local function totals(sim, ids, c)
  local ke, P, L = 0, {0, 0, 0}, {0, 0, 0}
  for _, i in ipairs(ids) do
    local p = sim:particle(i)
    local m, rad = p.species.mass, p.species.radius
    local v, w, r = p.velocity, p.spin, p.position
    local I = 0.4 * m * rad * rad
    ke = ke + 0.5 * m * (v[1]^2 + v[2]^2 + v[3]^2) + 0.5 * I * (w[1]^2 + w[2]^2 + w[3]^2)
    local arm = cross({r[1] - c[1], r[2] - c[2], r[3] - c[3]}, v)
    for k = 1, 3 do
      P[k] = P[k] + m * v[k]
      L[k] = L[k] + m * arm[k] + I * w[k]
    end
  end
  return ke, P, L
end

local function norm(a) return math.sqrt(a[1]^2 + a[2]^2 + a[3]^2) end
local function diff(a, b) return {a[1] - b[1], a[2] - b[2], a[3] - b[3]} end

-- Runs one impact; returns the relative kinetic-energy change and the momentum errors.
local function impact(a, b, e, mu, deg, spin)
  local sim = collide.scene(a, b, {e = e, tn = tn, mu = mu, kt_kn = 2 / 7}, tn / 100)
  local th, v = math.rad(deg), 0.5
  local ids, c
  if b == "plate" then
    ids = {sim:add(a, {0.025, 0.025, R + 1e-5}, {v * math.sin(th), 0, -v * math.cos(th)})}
    c = {0.025, 0.025, 0}
  else
    -- i moves along x; j sits so that the line of centres makes angle th with x at contact
    local y, xj = 2 * R * math.sin(th), 0.02 + 2 * R * math.cos(th) + 1e-5
    ids = {sim:add(a, {0.02, 0.025, 0.01}, {v, 0, 0}), sim:add(b, {xj, 0.025 + y, 0.01}, {0, 0, 0})}
    c = {0.02 + R * math.cos(th), 0.025 + R * math.sin(th), 0.01}
  end
  sim:particle(ids[1]).spin = {0, spin, spin / 2}
  local ke0, P0, L0 = totals(sim, ids, c)
  sim:run{steps = 400}
  local ke1, P1, L1 = totals(sim, ids, c)
  local dP, dL = 0, 0
  if b ~= "plate" then
    dP = norm(diff(P1, P0)) / norm(P0)
    dL = norm(diff(L1, L0)) / math.max(norm(L0), P0[1] * R)
  end
  if os.getenv("VERBOSE") then print(e, a, b, deg, spin, (ke1 - ke0) / ke0) end
  return (ke1 - ke0) / ke0, dP, dL
end

local angles = {0, 10, 30, 45, 60, 70, 76, 80, 85, 89}
local function sweep(e_of, label, bound)
  local worst, wP, wL, count = -math.huge, 0, 0, 0
  for _, ty in ipairs(collide.types) do
    for _, deg in ipairs(angles) do
      for _, spin in ipairs{0, 300} do
        local g, dP, dL = impact(ty[1], ty[2], e_of(ty), 0.5, deg, spin)
        worst, wP, wL, count = math.max(worst, g), math.max(wP, dP), math.max(wL, dL), count + 1
      end
    end
  end
  C.check(worst <= bound, "%s: largest relative kinetic-energy change over %d impacts: %.3e (bound %.1e)",
          label, count, worst, bound)
  C.check(wP <= 1e-12, "%s: largest relative change of linear momentum (particle pairs): %.2e", label, wP)
  C.check(wL <= 1e-10, "%s: largest relative change of angular momentum about the contact point: %.2e", label, wL)
end

-- the baseline restitutions: energy strictly never grows
sweep(function(ty) return ty[3] end, "baseline e_n", 1e-12)
-- e_n = 1: the frictionless head-on impact itself returns a little more energy than it took
-- (Verlet's O(dt^2) error of the spring); friction must add nothing on top of that
local elastic = -math.huge
for _, ty in ipairs(collide.types) do elastic = math.max(elastic, (impact(ty[1], ty[2], 1, 0, 0, 0))) end
print(string.format("e_n = 1, mu = 0, head-on: largest energy change %.2e (the spring's discretisation)", elastic))
sweep(function() return 1 end, "e_n = 1 with friction", math.max(elastic, 0) * 1.0001 + 1e-12)
C.finish()
