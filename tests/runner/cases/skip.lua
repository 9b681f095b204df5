local T = require "bilayer.test"
T.skip("needs 4 threads")
