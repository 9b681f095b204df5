-- SPDX-License-Identifier: GPL-3.0-or-later
-- tests/resume/plain.lua: a run with nothing attached (no observer, output or callback), whose
-- steps do the next step's first half at their end (src/engine/integrate.c), for plain.sh, which
-- interrupts it and resumes it. A first run of 10 steps with a callback writes started.txt,
-- so that the signal lands in the long run; the scenario prints a checksum of the final state.
local threads = param("threads", 1)
local sim = bilayer.baseline{nx = 16, ny = 16, c = 0.3, seed = 5, threads = threads, thread_min = 0}
sim:run{steps = 10, every = 10, callback = function()
  local f = assert(io.open("started.txt", "w"))
  f:close()
end}
sim:run{time = 0.8, checkpoint = {file = "plain.ck.h5"}}
local x, y, z, vx, vy, vz = sim:state()
local h = 0
for i = 1, #x do h = h + x[i] * 1.1 + y[i] * 1.3 + z[i] * 1.7 + vx[i] + vy[i] * 0.9 + vz[i] * 0.7 end
print(string.format("final step %d, checksum %.17g", sim.step, h))
