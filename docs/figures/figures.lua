-- SPDX-License-Identifier: GPL-3.0-or-later
-- figures.lua: the baseline with every observer that `bilayer plot` draws, short, for the
-- figures of docs/figures/ (docs/figures/make.sh runs it with mixing.lua and a coverage sweep).
--   bilayer scenario docs/figures/figures.lua [time=2] [transient=0.5]
local time = param("time", 2)
local transient = param("transient", 0.5)
local sim, heavy, light = bilayer.baseline{}
sim:output{file = "figures.h5", interval = 0.01, overwrite = true}
local start = transient
local first_light = heavy:count() + 1
sim:observe("velocity", {species = light, start = start})
sim:observe("velocity", {species = heavy, start = start})
sim:observe("energy", {interval = 1e-3})
sim:observe("energy", {species = heavy, interval = 1e-3})
sim:observe("energy", {species = light, interval = 1e-3})
sim:observe("first_collision", {species = light, partner = heavy, start = start})
sim:observe("correlation", {species = light, start = start, interval = 0.02})
sim:observe("trajectory", {particles = {first_light}, every = 10, start = start})
sim:run{time = time}
