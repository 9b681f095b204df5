local sim = bilayer.new{dt = 1e-5}
sim:species{name = "a", mass = 1e-5, radius = 1e-3}
sim:contact("plate", "plate", {e = 0.7, tn = 1e-3})
