local sim = bilayer.new{dt = 1e-5, box = {0.02, 0.02}}
local a = sim:species{name = "a", mass = 1e-5, radius = 1e-3}
sim:contact(a, a, {e = 0.7, tn = 1e-3})
sim:add(a, {0.01, 0.01, 0.005}, {0, 0, 0})
print(sim:particle(1).force)
