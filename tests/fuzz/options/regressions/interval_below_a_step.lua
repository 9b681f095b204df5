-- An output or observer interval far below the time step (1e-308, 5e-324) hung sim:run: the
-- next sample time grew by an amount lost in rounding (libFuzzer timeouts, 60 s and more)
local sim = bilayer.new{dt = 1e-5, box = {0.01, 0.01}}
local a = sim:species{name = 'a', mass = 1e-4, radius = 1e-3}
sim:contact(a, a, {e = 0.7, tn = 1e-3})
sim:contact(a, 'plate', {e = 0.7, tn = 1e-3})
sim:lattice(a, {nx = 3, ny = 4})
sim:observe('velocity', {species = a, interval = 5e-324})
sim:observe('energy', {interval = 1e-300})
sim:output{file = 'fz_interval.h5', interval = 1e-308, overwrite = true}
sim:run{steps = 3}
sim:close()
