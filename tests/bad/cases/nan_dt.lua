local sim = bilayer.new{dt = 0/0}
