local sim = bilayer.new{dt = 1e-5, box = {0.02, 0.02}, gravity = 0}
local a = sim:species{name = "a", mass = 1e-5, radius = 1e-3}
sim:contact(a, a, {e = 0.9, tn = 1e-3}); sim:contact(a, "plate", {e = 0.9, tn = 1e-3})
sim:add(a, {0.01, 0.01, 0.005}, {30, 0, 0})
sim:guards{checkpoint = ""}
sim:run{steps = 200}
