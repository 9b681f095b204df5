local sim = bilayer.new{dt = 1e-5, box = {0.02, 0.02}, gravity = 0}
local a = sim:species{name = "a", mass = 1e-5, radius = 1e-3}
sim:contact(a, a, {e = 0.9, tn = 1e-3}); sim:contact(a, "plate", {e = 0.9, tn = 1e-3})
sim:add(a, {0.01, 0.01, 0.005})
local j = sim:add(a, {0.014, 0.01, 0.005})
sim:particle(j).position = {0.0114, 0.01, 0.005} -- 60 % of R
sim:guards{checkpoint = "guard.ck.h5"}
sim:run{steps = 10}
