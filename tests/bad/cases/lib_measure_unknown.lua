-- a misspelt option of bilayer.measure_layers: refused before anything runs
local sim, heavy, light = bilayer.baseline{nx = 6, ny = 6}
bilayer.measure_layers(sim, {light}, {tme = 0.05})
