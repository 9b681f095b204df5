-- glued.lua: the baseline with the heavy layer glued to the plate (claim 4): the heavy spheres
-- ride the plate as a rough vibrating floor; they are not integrated and never collide with
-- each other. Prints the light layer's F and T_g.
--   bilayer scenario glued.lua [c=0.2] [gamma=2] [f=50] [time=12] [transient=2] [seed=1]
local c = param("coverage", 0.2)
local gamma = param("gamma", 2)
local f = param("frequency", 50)
local time = param("time", 12)
local transient = param("transient", 2)
local seed = param("seed", 1)

local sim, heavy, light = bilayer.baseline{coverage = c, gamma = gamma, frequency = f, seed = seed}
heavy:glue()
bilayer.default_output(sim, "glued")
print(string.format("glued: %d heavy spheres glued to the plate, %d light (c = %.2f), " ..
                    "Gamma = %.2f, f = %g Hz, %g s simulated", heavy:count(), light:count(), c,
                    gamma, f, time))
bilayer.measure_layers(sim, {light}, {time = time, transient = transient})
