local sim = bilayer.new{dt = 1e-5}
local a = sim:species{name = "a", mass = 1e-5, radius = 1e-3}
print(sim:plate{}.power)
