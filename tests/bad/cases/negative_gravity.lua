local sim = bilayer.new{dt = 1e-5, gravity = -9.81}
