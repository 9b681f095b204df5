-- checkpoint = true (a table or false is wanted)
local sim = bilayer.baseline{nx = 4, ny = 4}
sim:run{time = 0.01, checkpoint = true}
