local sim = bilayer.new{dt = 1e-5}
sim:species{name = "plate", mass = 1e-5, radius = 1e-3}
