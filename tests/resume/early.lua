-- SPDX-License-Identifier: GPL-3.0-or-later
-- tests/resume/early.lua: runs that end before their last step, for early.sh: the first is
-- ended by its callback returning false (at 0.03 s of its 1000), the second by an error that
-- the script catches; a checkpoint is written between runs (sim:checkpoint) or during the
-- third (every 0.2 s of simulated time): `where` says which. The scenario prints a checksum of
-- the final state. A resume replays the script, and must skip each early run to where it
-- ended, not to its last step, which the script alone cannot tell.
local where = param("where", "during")
local sim = bilayer.new{dt = 1e-5, box = {0.02, 0.02}, seed = 3}
local a = sim:species{name = "a", mass = 22.9e-6, radius = 1.5e-3}
sim:contact(a, a, {e = 0.7, tn = 1e-3})
sim:contact(a, "plate", {e = 0.7, tn = 1e-3})
sim:plate{gamma = 2, frequency = 50}
sim:scatter(a, {count = 5})
sim:run{time = 1000, interval = 0.01, progress = false, checkpoint = false,
        callback = function(s) return s.time < 0.03 - 1e-12 end}
print(string.format("the first run stopped at t = %.3f s", sim.time))
pcall(sim.run, sim, {time = 10, interval = 0.02, progress = false, checkpoint = false,
                                     callback = function(s) if s.time > 0.09 then error("enough") end end})
-- (a replay skips it: no callback, no error; the script sees the time where it ended)
print(string.format("the second run ended at t = %.3f s", sim.time))
if where == "between" then sim:checkpoint("early.ck.h5") end
sim:run{time = 0.5, progress = false,
        checkpoint = where == "during" and {file = "early.ck.h5", interval = 0.2} or false}
local x, y, z, vx, vy, vz = sim:state()
local h = 0
for i = 1, #x do h = h + x[i] * 1.1 + y[i] * 1.3 + z[i] * 1.7 + vx[i] + vy[i] * 0.9 + vz[i] * 0.7 end
print(string.format("final step %d, checksum %.17g", sim.step, h))
