local sim = bilayer.new{dt = 1e-5}
sim:species{name = "a", mass = 0/0, radius = 1e-3}
