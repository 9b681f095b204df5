-- a transient longer than the run: halved, and said on stderr (the run itself succeeds)
local sim, heavy, light = bilayer.baseline{nx = 6, ny = 6, c = 0.5}
bilayer.measure_layers(sim, {light}, {time = 0.2, transient = 0.5})
