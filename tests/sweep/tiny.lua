-- SPDX-License-Identifier: GPL-3.0-or-later
-- tiny.lua: the baseline on a 10 x 10 heavy layer, for the sweep tests: seconds per point, a
-- summary from bilayer.measure_layers, a checkpoint next to its output.
local c = param("coverage", 0.2)
local gamma = param("gamma", 2)
local time = param("time", 0.3)
local transient = param("transient", 0.1)
local seed = param("seed", 1)
local sim, heavy, light = bilayer.baseline{coverage = c, gamma = gamma, nx = 10, ny = 10, seed = seed}
bilayer.default_output(sim, "tiny", 0.1)
bilayer.measure_layers(sim, {light, heavy}, {time = time, transient = transient})
