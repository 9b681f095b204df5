-- an observer handle outlives sim:close(): using it is an error, not a read of freed memory
local sim = bilayer.baseline{nx = 6, ny = 6}
local o = sim:observe("energy", {})
sim:run{steps = 3}
sim:close()
o:result()
