-- modules_test.lua: the Lua library's files are submodules: `require "bilayer.<file>"` gives
-- what that file defines (the same functions the bilayer table holds), and every file loads on
-- its own into an empty table, so the order the binary loads them in does not matter.
--   bilayer test tests/scenarios/modules_test.lua root=SOURCE_DIR
local T = require "bilayer.test"
local root = param("root", ".")
local files = {"api", "options", "paper", "paper_report", "prelude", "repl", "report", "sweep", "sweep_collect", "sweep_command",
               "sweep_engines", "test"}
for _, name in ipairs(files) do
  local m = require("bilayer." .. name)
  local n, same = 0, true
  for k, v in pairs(m) do
    n = n + 1
    if name ~= "test" and bilayer[k] ~= v then same = false end
  end
  T.check(type(m) == "table" and n > 0 and same, "require \"bilayer.%s\": %d names%s", name, n,
          name ~= "test" and ", the same as in the bilayer table" or " (its own table)")
  local chunk, err = loadfile(root .. "/lua/bilayer/" .. name .. ".lua", "t")
  local ok, why = pcall(chunk or error, chunk and {} or err)
  T.check(ok, "lua/bilayer/%s.lua loads alone into an empty table%s", name, ok and "" or ": " .. tostring(why))
end
T.check((require "bilayer.sweep").sweep == bilayer.sweep, "require \"bilayer.sweep\".sweep is bilayer.sweep")
T.check(bilayer.near == nil, "the test checks stay in bilayer.test")
T.finish()
