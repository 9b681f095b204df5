-- the light layer is still falling when the run ends: nothing measured is an error, not F = nan
local sim, heavy, light = bilayer.baseline{nx = 6, ny = 6}
bilayer.measure_layers(sim, {light}, {time = 0.01, transient = 0.005})
