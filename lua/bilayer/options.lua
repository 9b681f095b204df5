-- SPDX-License-Identifier: GPL-3.0-or-later
-- options.lua: the library's option tables checked as the engine checks its own (an unknown
-- name with the known ones listed, a wrong type, a value out of range), and its errors raised
-- at the line of the script that called the library, never at a line of lua/bilayer/.
local bilayer = ...

local getinfo = debug and debug.getinfo -- kept: a script may set `debug` to something else

--- bilayer.raise(msg): error(msg) at the first Lua frame outside lua/bilayer/ (the user's line).
function bilayer.raise(msg)
  local level = 2
  while getinfo do
    local info = getinfo(level, "S")
    if not info then level = 0; break end
    if info.what ~= "C" and not info.source:find("^@lua/bilayer/") then break end
    level = level + 1
  end
  error(msg, level)
end

local function rethrow(ok, ...)
  if ok then return ... end
  local msg = ...
  if type(msg) ~= "string" then error(msg, 0) end
  local inside = msg:match("^lua/bilayer/[%w_]+%.lua:%d+: (.*)$")
  if inside then bilayer.raise(inside) end
  if msg:find("^[^\n:]+:%d+: ") then error(msg, 0) end -- already at a user's line
  bilayer.raise(msg)
end

--- bilayer.protect(f, ...): f(...); an error it raises comes again from the user's line.
function bilayer.protect(f, ...) return rethrow(pcall(f, ...)) end

local function finite(v) return type(v) == "number" and v == v and v - v == 0 end
local function integer(v) return finite(v) and math.tointeger(v) ~= nil end

-- kind = {what the value must be, test}
local kinds = {
  number = {"a finite number", finite},
  positive = {"a positive number", function(v) return finite(v) and v > 0 end},
  nonnegative = {"a number >= 0", function(v) return finite(v) and v >= 0 end},
  restitution = {"a number in (0, 1]", function(v) return finite(v) and v > 0 and v <= 1 end},
  count = {"an integer >= 1", function(v) return integer(v) and v >= 1 end},
  natural = {"an integer >= 0", function(v) return integer(v) and v >= 0 end},
  seed = {"a positive integer", function(v) return integer(v) and v >= 1 end},
  boolean = {"true or false", function(v) return type(v) == "boolean" end},
  string = {"a string", function(v) return type(v) == "string" end},
  ["function"] = {"a function", function(v) return type(v) == "function" end},
  table = {"a table", function(v) return type(v) == "table" end},
}

local function shown(v)
  if type(v) == "number" then return tostring(v) end
  if type(v) == "string" then return string.format("string %q", v) end
  return type(v)
end

--- o = bilayer.check_options(fn, o, spec, required): o (nil: none given) against spec, a table
--- {name = kind} with kind one of number, positive, nonnegative, restitution, count, seed,
--- boolean, string, function, table; `required` lists names that must be given. Returns o ({}
--- for nil). Errors name fn and come from the user's line.
function bilayer.check_options(fn, o, spec, required)
  if o == nil then o = {} end
  if type(o) ~= "table" then
    bilayer.raise(fn .. ": the options must be a table (got " .. type(o) .. ")")
  end
  local unknown, given = {}, {}
  for key in pairs(o) do
    if type(key) == "string" and spec[key] then given[#given + 1] = key
    else unknown[#unknown + 1] = tostring(key) end
  end
  if #unknown > 0 then -- every one, sorted: the message is the same from run to run
    local known = {}
    for name in pairs(spec) do known[#known + 1] = name end
    table.sort(known)
    table.sort(unknown)
    bilayer.raise(string.format("%s: unknown option '%s' (known: %s)", fn,
                                table.concat(unknown, "', '"), table.concat(known, ", ")))
  end
  table.sort(given)
  for _, key in ipairs(given) do
    local kind = kinds[spec[key]]
    if not kind[2](o[key]) then
      bilayer.raise(string.format("%s: option '%s' must be %s (got %s)", fn, key, kind[1],
                                  shown(o[key])))
    end
  end
  for _, name in ipairs(required or {}) do
    if o[name] == nil then bilayer.raise(string.format("%s: option '%s' is required", fn, name)) end
  end
  return o
end
