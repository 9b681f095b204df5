local sim = bilayer.new{dt = 1e-5, box = {0.02, 0.02}}
local a = sim:species{name = "a", mass = 1e-5, radius = 1e-3}
sim:add(a, {0.01, 0.01, 0.005})
sim:add(a, {0.0105, 0.01, 0.005})
