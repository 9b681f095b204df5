-- a library option of the wrong type
local sim = bilayer.baseline{nx = 6, ny = 6, gamma = "3"}
