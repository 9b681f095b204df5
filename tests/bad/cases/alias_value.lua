local c = param("coverage", 0.2)
local sim, heavy, light, plate = bilayer.baseline{nx = 4, ny = 4, c = c, f = 60}
io.stderr:write(string.format("coverage = %g, %d light, f = %g Hz\n", c, light:count(), plate.frequency))
