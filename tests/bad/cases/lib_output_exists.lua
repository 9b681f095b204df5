-- the shipped scenarios' output exists: the message says how to overwrite it
local f = io.open("lib_exists.h5", "w"); f:write("x"); f:close()
local sim = bilayer.baseline{nx = 6, ny = 6}
bilayer.default_output(sim, "lib_exists")
