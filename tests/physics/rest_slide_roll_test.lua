-- A sphere resting on the plate settles to the overlap m g / k_n; a sphere launched sliding on
-- the frictional plate decelerates at mu g and then rolls at 5/7 of its initial speed.
local C = require "bilayer.test"
local P = bilayer.paper
local g, tn, mu = 9.81, 1e-3, 0.5

local function scene(mass, e)
  local sim = bilayer.new{box = {0.05, 0.05}, dt = tn / 100, gravity = g, seed = 1}
  local s = sim:species{name = "ball", mass = mass, radius = P.radius}
  sim:contact(s, s, {e = e, tn = tn})
  sim:contact(s, "plate", {e = e, tn = tn, mu = mu, kt_kn = 2 / 7})
  sim:plate{}
  return sim, s
end

for _, mass in ipairs{P.heavy_mass, P.light_mass} do
  local e = 0.7
  local sim, s = scene(mass, e)
  local i = sim:add(s, {0.025, 0.025, P.radius + 1e-4})
  sim:run{time = 0.2}
  local kn = mass * (math.pi^2 + math.log(e)^2) / tn^2
  C.close(P.radius - sim:particle(i).z, mass * g / kn, 1e-9,
          string.format("resting overlap of a %.1f mg sphere (m g / k_n)", mass * 1e6))
end

local sim, s = scene(P.light_mass, 0.7)
local kn = P.light_mass * (math.pi^2 + math.log(0.7)^2) / tn^2
local v0 = 0.5
local i = sim:add(s, {0.01, 0.025, P.radius - P.light_mass * g / kn}, {v0, 0, 0})
local p = sim:particle(i)
local ts = 2 * v0 / (7 * mu * g) -- end of sliding
local t, v, w = {}, {}, {}
sim:run{time = 3 * ts, every = 10, callback = function()
  t[#t + 1], v[#v + 1], w[#w + 1] = sim.time, p.vx, p.wy
end}
-- least-squares slope over the middle of the sliding phase
local n, a, b, aa, ab = 0, 0, 0, 0, 0
local tail, ntail, spin = 0, 0, 0
for k = 1, #t do
  if t[k] > 0.2 * ts and t[k] < 0.8 * ts then
    n, a, b, aa, ab = n + 1, a + t[k], b + v[k], aa + t[k]^2, ab + t[k] * v[k]
  elseif t[k] > 1.5 * ts then
    tail, ntail, spin = tail + v[k], ntail + 1, spin + w[k]
  end
end
local slope = (n * ab - a * b) / (n * aa - a * a)
C.close(-slope, mu * g, 1e-3, "sliding deceleration (mu g)")
C.close(tail / ntail, 5 / 7 * v0, 1e-3, "rolling speed (5/7 v0), time-averaged")
-- rolling without slip: the contact point (lever arm R - overlap) is at rest on average
local arm = P.radius - P.light_mass * g / kn
C.close(spin / ntail * arm, tail / ntail, 1e-3, "rolling without slip: (R - xi) <w_y> against <v_x>")
C.finish()
