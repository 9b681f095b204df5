local sim = bilayer.new{dt = 1e-5, gravty = 9.81}
