local sim = bilayer.new{dt = 1e-5, box = {0.003, 0.003}}
local a = sim:species{name = "a", mass = 1e-5, radius = 1e-3}
sim:contact(a, a, {e = 0.7, tn = 1e-3}); sim:contact(a, "plate", {e = 0.7, tn = 1e-3})
sim:add(a, {0.0015, 0.0015, 0.005})
sim:run{steps = 1}
