-- a library option out of its range
local sim = bilayer.baseline{nx = 6, ny = 6, e = 1.5}
