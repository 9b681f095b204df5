-- SPDX-License-Identifier: GPL-3.0-or-later
-- tests/resume/refused.lua: a short run with an output and a checkpoint (every 0.02 s of
-- simulated time), for refused.sh, which resumes it with another coverage (refused: another
-- number of particles) and then as it was.
local c = param("c", 0.3)
local sim, heavy, light = bilayer.baseline{nx = 6, ny = 6, c = c, seed = 7}
sim:output{file = "refused.h5", interval = 0.005}
sim:observe("velocity", {species = light, interval = 0.002})
sim:run{time = 0.05, progress = false, checkpoint = {file = "refused.ck.h5", interval = 0.02}}
print(string.format("final step %d", sim.step))
