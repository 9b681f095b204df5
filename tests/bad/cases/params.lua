local c = param("c", 0.2)
local sim = bilayer.new{dt = 1e-5, box = {0.02, 0.02}}
