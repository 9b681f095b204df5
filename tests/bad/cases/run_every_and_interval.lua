-- both ways of saying how often the callback runs
local sim = bilayer.baseline{nx = 4, ny = 4}
sim:run{time = 0.01, every = 10, interval = 0.001, callback = function() end}
