local sim, heavy, light = bilayer.baseline{nx = 10, ny = 10}
sim:scatter(light, {coverage = -1})
