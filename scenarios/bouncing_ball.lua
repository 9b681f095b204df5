-- bouncing_ball.lua: one sphere on the vibrated plate; prints its height and the plate's once
-- per plate period. Above Gamma = pi (1 - e)/(1 + e) (0.55 at e = 0.7) the ball can leave the
-- plate once a period (period-1 bouncing); as Gamma grows that motion doubles its period and
-- turns chaotic (the bouncing-ball map): at the default Gamma = 2 the height printed once a
-- period wanders from period to period (between about 1.5 and 4.4 mm over 25 s).
--   bilayer scenario bouncing_ball.lua [gamma=2] [f=50] [e=0.7] [time=0.2]
local gamma, f, e = param("gamma", 2), param("frequency", 50), param("e_n", 0.7)
local time = param("time", 0.2)

local sim = bilayer.new{box = {0.02, 0.02}, dt = 1e-5, gravity = 9.81, seed = 1}
local ball = sim:species{name = "ball", mass = 22.9e-6, radius = 1.5e-3}
sim:contact(ball, ball, {e = e, tn = 1e-3})
sim:contact(ball, "plate", {e = e, tn = 1e-3, mu = 0.5})
local plate = sim:plate{gamma = gamma, frequency = f}
local p = sim:particle(sim:add(ball, {0.01, 0.01, 0.005}))
sim:run{time = time, interval = 1 / f, callback = function()
  print(string.format("t = %.3f s  ball z = %.3f mm  plate z = %.3f mm", sim.time, p.z * 1e3,
                      plate.height * 1e3))
end}
