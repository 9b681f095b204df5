local sim = bilayer.new{dt = -1e-5}
