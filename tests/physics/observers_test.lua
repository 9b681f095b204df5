-- Observers against scripted cases: collisions counts exactly the collisions of a scripted
-- sequence of binary collisions, with the right partners and velocities; correlation of
-- independent random velocities is zero within error; mixing and trajectory see what happens.
local C = require "bilayer.test"
local collide = require "collide"
local P = bilayer.paper
local R, tn = P.radius, 1e-3

-- Light A hits heavy H head-on (lh), bounces back into light B (ll, counted for A and B);
-- light D falls onto the fixed plate (plate). No gravity: D is thrown down.
local sim, sp = collide.scene("light", "heavy", {e = 0.7, tn = tn, mu = 0}, tn / 100)
sim:contact("light", "light", {e = 0.7, tn = tn, mu = 0})
sim:contact("light", "plate", {e = 0.7, tn = tn, mu = 0})
local A = sim:add("light", {0.025, 0.025, 0.01}, {0.5, 0, 0})
local H = sim:add("heavy", {0.025 + 2 * R + 1e-4, 0.025, 0.01}, {0, 0, 0})
local B = sim:add("light", {0.025 - 2 * R - 3e-3, 0.025, 0.01}, {0, 0, 0})
local D = sim:add("light", {0.01, 0.01, R + 1e-4}, {0, 0, -0.3})
local obs = sim:observe("collisions", {species = "light"})
local traj = sim:observe("trajectory", {particles = {A}, every = 10})
sim:run{time = 0.1}
local r = obs:result()
-- count[k]: partner species k (1 heavy, 2 light), 3 the plate
C.check(r.count[1] == 1 and r.count[2] == 2 and r.count[3] == 1,
        "collisions by partner: heavy %d, light %d, plate %d (expected 1, 2, 1)", r.count[1], r.count[2], r.count[3])
local M, m = P.light_mass, P.heavy_mass
for k = 1, #r.particle do
  if r.particle[k] == A and r.partner[k] == 1 then
    local want = 0.5 * (M - 0.7 * m) / (M + m)
    C.close(r.vx[k], 0.5, 1e-12, "lh: velocity of A before the collision")
    C.close(r.vx_after[k], want, 1e-3, "lh: velocity of A after it (1D restitution formula)")
    C.close(r.t_end[k] - r.t_start[k], tn, 0.02, "lh: collision duration (to a step)")
  end
  if r.particle[k] == D then
    C.close(r.vz_after[k], 0.3 * 0.7, 1e-3, "plate: rebound speed of D (e v)")
  end
end
local marks = traj:result()
C.check(#marks.mark_time == 2 and marks.mark_partner[1] == 1 and marks.mark_partner[2] == 2,
        "trajectory of A marks %d collision points: heavy then light", #marks.mark_time)
C.check(#marks.time > 900, "trajectory of A: %d positions", #marks.time)

-- correlation of independent random velocities: zero within error at every distance
local gas = bilayer.new{box = {0.3, 0.3}, dt = 1e-6, gravity = 0, seed = 5}
local g = gas:species{name = "g", mass = M, radius = R}
gas:contact(g, g, {e = 0.7, tn = tn}); gas:contact(g, "plate", {e = 0.7, tn = tn})
math.randomseed(17)
for iy = 0, 59 do
  for ix = 0, 59 do
    gas:add(g, {(ix + 0.5) * 0.005, (iy + 0.5) * 0.005, 0.01},
            {math.random() - 0.5, math.random() - 0.5, 0})
  end
end
local corr = gas:observe("correlation", {species = g, rmax = 0.05, bins = 20, every = 1})
gas:run{steps = 1}
local c = corr:result()
local worst = 0
for b = 1, #c.r do
  if c.pairs[b] > 0 then
    worst = math.max(worst, math.abs(c.C_par[b]) / c.C_par_err[b], math.abs(c.C_perp[b]) / c.C_perp_err[b])
  end
end
C.check(worst < 4, "correlation of independent velocities: largest |C| is %.2f standard errors", worst)
-- a camera-frame velocity (displacement over the frame) equals v in free flight
local free = bilayer.new{box = {0.1, 0.1}, dt = 1e-5, gravity = 0, seed = 2}
local fs = free:species{name = "f", mass = M, radius = R}
free:contact(fs, fs, {e = 0.7, tn = tn}); free:contact(fs, "plate", {e = 0.7, tn = tn})
free:add(fs, {0.05, 0.05, 0.01}, {0.3, -0.2, 0.1})
free:add(fs, {0.02, 0.05, 0.01}, {-0.1, 0.25, -0.05})
local cam = free:observe("velocity", {species = fs, interval = 2e-3, frame = 1e-3, range = 1})
local inst = free:observe("velocity", {species = fs, interval = 2e-3, range = 1})
local calls = 0
free:observe(function(s) calls = calls + 1 end, {interval = 1e-3})
free:run{time = 0.02}
local a, b = cam:result(), inst:result()
C.close(a.m2_x[3], b.m2_x[3], 1e-9, "camera-frame <vx^2> in free flight equals the instantaneous one")
C.check(calls == 21, "a Lua function observer at 1 ms over 20 ms was called %d times (21 expected)", calls)

-- mixing order parameter and snapshot on a placed configuration: two of four light particles
-- below the heavy layer's mean height plus R
local mix = bilayer.new{box = {0.05, 0.05}, dt = 1e-5, gravity = 0, seed = 2}
local h = mix:species{name = "h", mass = P.heavy_mass, radius = R}
local l = mix:species{name = "l", mass = M, radius = R}
for _, pair in ipairs{{h, h}, {h, l}, {l, l}, {h, "plate"}, {l, "plate"}} do
  mix:contact(pair[1], pair[2], {e = 0.7, tn = tn})
end
mix:add(h, {0.01, 0.01, 0.002}); mix:add(h, {0.03, 0.03, 0.002})
mix:add(l, {0.01, 0.03, 0.0025}); mix:add(l, {0.03, 0.01, 0.0030})
mix:add(l, {0.02, 0.02, 0.0070}); mix:add(l, {0.04, 0.04, 0.0080})
local mo = mix:observe("mixing", {species = h, partner = l, every = 1})
local so = mix:observe("snapshot", {every = 1})
mix:run{steps = 1}
local mr, sr = mo:result(), so:result()
C.check(mr.mixing[1] == 0.5, "mixing order parameter of the placed configuration: %.3f (0.5)", mr.mixing[1])
C.check(#sr.x == 6 and sr.species[3] == 2, "snapshot holds %d particles with their species", #sr.x)

-- every = 1 samples every step however long the run (the summed interval drifted by round-off
-- and dropped a sample after about 2 x 10^5 of them); every = 7 every seventh step
local lone = bilayer.new{box = {0.05, 0.05}, dt = 1e-5, gravity = 0, seed = 1}
lone:species{name = "a", mass = 1e-4, radius = 1e-3}
lone:contact("a", "a", {e = 0.7, tn = 1e-3})
lone:contact("a", "plate", {e = 0.7, tn = 1e-3})
lone:plate{}
lone:add("a", {0.01, 0.01, 0.01}, {0, 0, 0})
lone:run{steps = 1000}
local each, seventh = lone:observe("energy", {every = 1}), lone:observe("energy", {every = 7})
lone:run{steps = 300000}
C.check(#each:result().time == 300000, "every = 1 over 300000 steps: %d samples",
        #each:result().time)
C.check(#seventh:result().time == 300000 // 7 + 1, "every = 7: %d samples (%d)",
        #seventh:result().time, 300000 // 7 + 1)
C.finish()
