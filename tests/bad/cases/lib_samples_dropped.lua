-- the light layer falls for about 25 ms before it moves sideways: the sample times the velocity
-- observer skipped are said on stderr (the run itself succeeds)
local sim, heavy, light = bilayer.baseline{nx = 6, ny = 6, c = 0.5}
bilayer.measure_layers(sim, {light}, {time = 0.1, transient = 0.005})
