local sim = bilayer.new{dt = 1e-5}
sim:contact(42, "plate", {e = 0.7, tn = 1e-3})
