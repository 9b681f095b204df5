-- a parameter without a default must be given on the command line
local n = param("n")
local sim = bilayer.new{dt = 1e-5, box = {0.02, 0.02}}
