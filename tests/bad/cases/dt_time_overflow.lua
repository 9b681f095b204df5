local sim = bilayer.new{dt = 1e308, box = {0.006, 0.008}}
sim:observe("power")
sim:run{steps = 1000000000}
