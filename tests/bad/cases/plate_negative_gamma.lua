local sim = bilayer.new{dt = 1e-5, box = {0.02, 0.02}}
local a = sim:species{name = "a", mass = 1e-5, radius = 1e-3}
sim:contact(a, a, {e = 0.7, tn = 1e-3})
sim:contact(a, "plate", {e = 0.7, tn = 1e-3})
sim:plate{gamma = -2, frequency = 50}
