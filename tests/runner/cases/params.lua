local T = require "bilayer.test"
local c = param("c", 0.2)
T.check(c == 0.4, "c from the command line: %g", c)
T.finish()
