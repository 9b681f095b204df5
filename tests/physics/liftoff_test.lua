-- A ball on the vibrating plate (e_n near 0): it lifts off where Gamma sin(phase) = 1, and it
-- never leaves the plate for Gamma < 1.
local C = require "bilayer.test"
local P = bilayer.paper
local g, tn, f = 9.81, 1e-4, 50

local function ball_on_plate(gamma)
  local sim = bilayer.new{box = {0.05, 0.05}, dt = tn / 100, gravity = g, seed = 1}
  local s = sim:species{name = "ball", mass = P.light_mass, radius = P.radius}
  sim:contact(s, s, {e = 0.05, tn = tn})
  sim:contact(s, "plate", {e = 0.05, tn = tn, mu = 0})
  local plate = sim:plate{gamma = gamma, frequency = f}
  local kn = P.light_mass * (math.pi^2 + math.log(0.05)^2) / tn^2
  -- resting on the plate and moving with it at t = 0 (plate velocity A w)
  local i = sim:add(s, {0.025, 0.025, P.radius - P.light_mass * g / kn},
                    {0, 0, plate.amplitude * 2 * math.pi * f})
  return sim, sim:particle(i), plate
end

for _, gamma in ipairs{1.5, 2, 3} do
  local sim, p, plate = ball_on_plate(gamma)
  local phase
  sim:run{time = 1 / f, every = 1, callback = function()
    if P.radius - (p.z - plate.height) < 0 then phase = plate.phase return false end
  end}
  local want = math.asin(1 / gamma)
  C.check(phase and math.abs(phase - want) < 0.02,
          "Gamma = %.1f: lift-off at phase %.4f rad, Gamma sin(phase) = 1 at %.4f", gamma,
          phase or -1, want)
end

local sim, p, plate = ball_on_plate(0.8)
local left = false
sim:run{time = 10 / f, every = 1, callback = function()
  if P.radius - (p.z - plate.height) < 0 then left = true return false end
end}
C.check(not left, "Gamma = 0.8: the ball stays on the plate for 10 periods")
C.finish()
