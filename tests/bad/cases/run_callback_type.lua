-- a callback that is not a function
local sim = bilayer.baseline{nx = 4, ny = 4}
sim:run{time = 0.01, every = 10, callback = 5}
