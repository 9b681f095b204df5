-- a user's regression test that no longer holds: F of a made-up measurement against a reference
local T = require "bilayer.test"
T.within_sigma(3.25, 0.03, 3.11, 3, "light F at c = 0.3")
T.finish()
