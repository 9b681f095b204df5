-- SPDX-License-Identifier: GPL-3.0-or-later
-- tests/resume/callback_step.lua: a run whose periodic checkpoints fall on the steps of its
-- callback (every 200 steps both, as a wall-time checkpoint falls on a callback's step of 1000),
-- for callback_step.sh. The callback ramps Gamma (what a mixing experiment does) and, with
-- stop=N, returns false at step N (from the simulation's state: a callback's own counters live in
-- Lua, which a checkpoint does not hold); a second run follows, on the Gamma the first left. The checkpoint is written before the callback of its
-- step runs: a resume must run that callback (before, it went on without it: a ramp one step
-- behind, a run that did not stop where it had stopped).
local stop = param("stop", 0)
local output = param("output", "")
local e_n = param("e_n", 0.7) -- (e= is its alias: a resume may override it by either name)
local sim = bilayer.new{dt = 1e-5, box = {0.02, 0.02}, seed = 5}
local a = sim:species{name = "a", mass = 22.9e-6, radius = 1.5e-3}
sim:contact(a, a, {e = e_n, tn = 1e-3})
sim:contact(a, "plate", {e = e_n, tn = 1e-3})
sim:plate{gamma = 2, frequency = 50}
sim:scatter(a, {count = 6})
if output ~= "" then sim:output{file = output, interval = 0.002, overwrite = true} end
sim:run{steps = 1600, every = 200, progress = false,
        checkpoint = {file = "cs.ck.h5", interval = 200e-5},
        callback = function(s)
          s.plate_object.gamma = s.plate_object.gamma + 0.25
          return not (stop > 0 and s.step >= stop)
        end}
-- a second run, on the Gamma the first left (its last callback's included)
sim:run{steps = 1000, progress = false, checkpoint = false}
local x, y, z, vx, vy, vz = sim:state()
local h = 0
for i = 1, #x do h = h + x[i] * 1.1 + y[i] * 1.3 + z[i] * 1.7 + vx[i] + vy[i] * 0.9 + vz[i] * 0.7 end
print(string.format("final step %d, Gamma %.17g, checksum %.17g", sim.step,
                    sim.plate_object.gamma, h))
