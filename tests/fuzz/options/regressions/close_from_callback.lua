-- sim:close() from a callback of a running sim:run (a between-chunks callback, an observer
-- function, a plate motion) freed the simulation under the step: heap-use-after-free (ASan)
local sim = bilayer.new{dt = 1e-5, box = {0.01, 0.01}}
local a = sim:species{name = 'a', mass = 1e-4, radius = 1e-3}
sim:contact(a, a, {e = 0.7, tn = 1e-3})
sim:contact(a, 'plate', {e = 0.7, tn = 1e-3})
sim:lattice(a, {nx = 3, ny = 4})
print(pcall(sim.run, sim, {steps = 5, every = 1, callback = function(s) s:close() end}))
sim:observe(function(s) s:close() end, {every = 1})
print(pcall(sim.run, sim, {steps = 5}))
sim:plate{motion = function(t) sim:close() return 0, 0 end}
print(pcall(sim.run, sim, {steps = 5}))
print(pcall(sim.run, sim, {steps = 1, every = 1, callback = function(s) error('x') end}))
sim:close()
print(sim)
