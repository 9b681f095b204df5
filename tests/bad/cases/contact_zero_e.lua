local sim = bilayer.new{dt = 1e-5}
local a = sim:species{name = "a", mass = 1e-5, radius = 1e-3}
sim:contact(a, a, {e = 0, tn = 1e-3})
