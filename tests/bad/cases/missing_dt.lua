local sim = bilayer.new{seed = 3}
