-- a field of the simulation set (read only)
local sim = bilayer.baseline{nx = 4, ny = 4}
sim.time = 5
