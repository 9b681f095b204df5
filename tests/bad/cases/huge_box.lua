-- a box of 1e300 m: refused (the cell grid would not fit in memory)
local sim = bilayer.new{dt = 1e-5, box = {1e300, 0.1}}
