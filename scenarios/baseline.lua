-- baseline.lua: the paper's baseline (docs/model.md): 2500 heavy spheres on a plate
-- vibrated at Gamma = 2, f = 50 Hz, light spheres at coverage c on top. Prints the horizontal
-- flatness F and the granular temperature of each layer after a transient.
--   bilayer scenario baseline.lua [c=0.2] [gamma=2] [f=50] [time=12] [transient=2] [seed=1]
local c = param("coverage", 0.2)
local gamma = param("gamma", 2)
local f = param("frequency", 50)
local mu = param("mu", 0.5)
local time = param("time", 12)           -- simulated seconds, transient included
local transient = param("transient", 2)  -- seconds not measured (docs/model.md)
local seed = param("seed", 1)

local sim, heavy, light = bilayer.baseline{coverage = c, gamma = gamma, frequency = f, mu = mu, seed = seed}
bilayer.default_output(sim, "baseline")
print(string.format("baseline: %d heavy + %d light (c = %.2f), Gamma = %.2f, f = %g Hz, mu = %.2f, " ..
                    "dt = %g s, seed %d, %g s simulated", heavy:count(), light:count(), c, gamma,
                    f, mu, sim.dt, seed, time))
bilayer.measure_layers(sim, {light, heavy}, {time = time, transient = transient})
