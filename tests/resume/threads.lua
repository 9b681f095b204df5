-- SPDX-License-Identifier: GPL-3.0-or-later
-- tests/resume/threads.lua: a two-thread run with nothing attached (no observer, output or
-- callback, so its steps meet at the fewest barriers), for threads.sh, which interrupts it.
-- A short first run with a callback writes started.txt, so that the signal lands in the long one.
local sim = bilayer.baseline{nx = 16, ny = 16, c = 0.3, seed = 5, threads = 2, thread_min = 0}
assert(sim.threads_used == 2, "the run does not take both threads")
sim:run{steps = 10, every = 10, callback = function()
  local f = assert(io.open("started.txt", "w"))
  f:close()
end}
sim:run{time = 50, checkpoint = {file = "threads.ck.h5"}}
print("not interrupted")
