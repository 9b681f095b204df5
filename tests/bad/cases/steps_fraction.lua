-- a count given as a fraction: the message shows the value, not its type
local sim = bilayer.baseline{nx = 4, ny = 4}
sim:run{steps = 10.5}
