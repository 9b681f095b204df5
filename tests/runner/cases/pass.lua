local T = require "bilayer.test"
T.near(0.1 + 0.2, 0.3, {abs = 1e-12}, "a sum")
T.finish()
