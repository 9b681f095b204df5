-- api_test.lua: the declarations of lua/bilayer/api.lua (help() and docs/api.md) match the
-- bindings: every method of every bilayer type and every function of the module is declared,
-- every declared method exists, and docs/api.md is what bilayer.api_markdown() makes.
--   bilayer scenario tests/scenarios/api_test.lua [write=true]   (write=true regenerates docs/api.md)
local check = require "bilayer.test"
local write = param("write", false)
local root = param("root", "")

local sim, heavy, light, plate = bilayer.baseline{nx = 4, ny = 4, c = 0.1}
local obs = sim:observe("energy", {})
local p = sim:particle(1)
local objects = {["bilayer.sim"] = sim, ["bilayer.species"] = heavy, ["bilayer.plate"] = plate,
                 ["bilayer.particle"] = p, ["bilayer.observer"] = obs}

-- the sim's methods live in its metatable's methods table: each must be declared
local declared = {}
for _, t in ipairs(bilayer.api) do
  for _, e in ipairs(t.entries) do declared[t.type .. " " .. e.name] = e end
end
for name in pairs(getmetatable(sim).methods) do
  check.check(declared["bilayer.sim " .. name] ~= nil, "sim:%s is declared in api.lua", name)
end
for name, v in pairs(bilayer) do
  if type(name) == "string" and not name:match("^_") and type(v) == "function" then
    local e = declared["bilayer " .. name]
    check.check(e ~= nil or name:match("^api_") or name == "pretty" or name == "complete" or
                name == "help", "bilayer.%s is declared in api.lua (or is the prompt's own)", name)
  end
end
-- every declared method and field of an object answers
for _, t in ipairs(bilayer.api) do
  local o = objects[t.type]
  for _, e in ipairs(t.entries) do
    if o and e.name ~= "motion" then
      local ok, v = pcall(function() return o[e.name] end)
      check.check(ok and v ~= nil, "%s.%s exists", t.type, e.name)
    elseif t.type == "bilayer" and e.name ~= "param" then
      check.check(bilayer[e.name] ~= nil, "bilayer.%s exists", e.name)
    end
  end
end
-- help and completion work from the same table
_G.sim = sim
check.check(#bilayer.complete("sim:ru") == 1 and bilayer.complete("sim:ru")[1] == "sim:run",
            "sim:ru completes to sim:run")
local fields = bilayer.complete("sim.ti")
check.check(#fields == 1 and fields[1] == "sim.time", "sim.ti completes to sim.time")
check.check(bilayer.pretty({1, a = {b = 2}}) == "{1, a = {b = 2}}", "tables print readably")
-- docs/api.md is current
local path = (root ~= "" and root .. "/" or "") .. "docs/api.md"
local text = bilayer.api_markdown()
if write then
  local f = assert(io.open(path, "w"))
  f:write(text)
  f:close()
  print("wrote " .. path)
end
local f = io.open(path)
local current = f and f:read("a")
if f then f:close() end
check.check(current == text, "%s is current (regenerate: bilayer scenario " ..
            "tests/scenarios/api_test.lua write=true)", path)
check.finish()
