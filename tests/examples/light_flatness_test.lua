-- light_flatness_test.lua: a user's regression test of their own experiment. The light layer's
-- flatness F on a small baseline is pinned to a stored reference with its error; the test
-- fails when a change moves F by more than 3 combined standard errors.
--   bilayer test light_flatness_test.lua                 check against the reference
--   bilayer test light_flatness_test.lua refresh=true    measure again and store the reference
local T = require "bilayer.test"
local refresh = param("refresh", false)
local here = debug.getinfo(1, "S").source:match("^@(.*/)") or "./"
local reference = here .. "light_flatness.ref.lua"

local sim, heavy, light = bilayer.baseline{nx = 12, ny = 12, c = 0.3, seed = 7}
sim:run{time = 0.5}                                         -- transient
local v = sim:observe("velocity", {species = light})
sim:run{time = 4}
local r = v:result()
if refresh then
  bilayer.save_table(reference, {F = r.F_h, err = r.F_h_err})
  print(string.format("stored F = %.4f +- %.4f in %s", r.F_h, r.F_h_err, reference))
end
local ref = dofile(reference)
T.agree(r.F_h, r.F_h_err, ref.F, ref.err, 3, "light F (12 x 12, c = 0.3)")
T.finish()
