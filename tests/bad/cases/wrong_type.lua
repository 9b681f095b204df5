local sim = bilayer.new{dt = 1e-5}
sim:species{name = "a", mass = "heavy", radius = 1e-3}
