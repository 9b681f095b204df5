-- an engine error inside the library names this line, not lua/bilayer/paper.lua
local sim = bilayer.baseline{nx = 6, ny = 6, c = 20}
