local sim = bilayer.new{dt = 1e-5}
sim:view{port = 0, token = "x"}
