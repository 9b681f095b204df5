-- Found by the option fuzzer (ASan replay of the fast run's corpus): a velocity observer in
-- frame mode allocated its start-of-frame positions for the particles of its first frame, so
-- particles added (or restored from a bigger checkpoint) afterwards were written past the end
-- of that buffer (heap-buffer-overflow in obs_velocity.c). It now grows with the particles, and a
-- frame during which the species gained or lost particles is dropped.
local sim = bilayer.new{dt = 1e-5, box = {0.01, 0.01}}
local a = sim:species{name = 'a', mass = 1e-4, radius = 1e-3}
sim:contact(a, a, {e = 0.7, tn = 1e-3})
sim:contact(a, 'plate', {e = 0.7, tn = 1e-3})
sim:lattice(a, {nx = 4, ny = 4})
local o = sim:observe('velocity', {species = a, frame = 3e-5, interval = 1e-4})
sim:run{steps = 25}
for j = 0, 2 do
  for _, y in ipairs{0.0015, 0.0045} do sim:add(a, {0.0015 + 0.0026 * j, y, 0.006}, {0, 0, 0}) end
end
sim:run{steps = 25, callback = function(s) s:add(a, {0.0015 + 0.0026 * (s.step % 3), 0.003, 0.009}, {0, 0, 0}) end, every = 7}
sim:checkpoint('fz_vframe.ck.h5')
sim:run{steps = 25}
