-- check.lua: the checks of the project's Lua tests are the shipped module bilayer.test
-- (lua/bilayer/test.lua); this name is kept for the tests that require "check".
return require "bilayer.test"
