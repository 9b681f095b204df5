local sim, heavy, light, plate = bilayer.baseline{nx = 4, ny = 4}
plate.frequency = 1e308
