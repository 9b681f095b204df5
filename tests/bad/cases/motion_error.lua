local sim = bilayer.new{dt = 1e-5, box = {0.02, 0.02}}
local a = sim:species{name = "a", mass = 1e-5, radius = 1e-3}
sim:contact(a, a, {e = 0.7, tn = 1e-3})
sim:contact(a, "plate", {e = 0.7, tn = 1e-3})
sim:add(a, {0.01, 0.01, 0.005})
sim:plate{motion = function(t) if t > 1e-4 then return "high" end return 0 end}
sim:run{steps = 100}
