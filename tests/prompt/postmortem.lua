-- tests/prompt/postmortem.lua: a scenario that fails after building its scene, for the
-- post-mortem test: at the prompt its locals are globals.
local sim, heavy, light, plate = bilayer.baseline{nx = 10, ny = 10, c = 0.2}
local marker = "kept"
sim:run{steps = 10}
error("the scenario fails here")
