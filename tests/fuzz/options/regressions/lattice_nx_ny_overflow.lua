-- sim:lattice checked nx * ny <= 1e8 after multiplying: math.maxinteger overflowed (UBSan)
local sim = bilayer.new{dt = 1e-5, box = {0.01, 0.01}}
local a = sim:species{name = 'a', mass = 1e-4, radius = 1e-3}
assert(not pcall(sim.lattice, sim, a, {nx = 3, ny = math.maxinteger}))
assert(not pcall(sim.lattice, sim, a, {nx = math.maxinteger, ny = 50}))
