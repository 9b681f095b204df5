-- SPDX-License-Identifier: GPL-3.0-or-later
-- prelude.lua: scenario parameters. param(name, default) reads name=value from the command
-- line (converted to the default's type); check_params rejects names nobody declared. It runs
-- at the first sim:run (and in bilayer.default_output, before the file is made); a parameter
-- declared after that is refused, since a typo of it could no longer be told from a new name.
local bilayer = ...

local declared, order = {}, {}
local checked = false -- check_params has run: the set of names is closed

local function script()
  local s = bilayer._script
  return (s and s ~= "") and s or "bilayer"
end

--- Whether this process only answers a sweep's question: would the scenario take these
--- parameters (BILAYER_PARAMS_ONLY=1, bilayer.sweep's check before its tasks start)?
function bilayer._params_only() return os.getenv("BILAYER_PARAMS_ONLY") == "1" end

-- A refused parameter: an error, or, where a sweep only asks (bilayer._params_only), the message
-- and exit status 3, which tells a refusal from the other ways a scenario can fail.
local function refuse(message)
  if bilayer._params_only() then
    io.stderr:write(message, "\n")
    os.exit(3, true)
  end
  error(message, 0)
end

local function convert(name, text, default)
  local kind = type(default)
  if kind == "number" then
    local v = tonumber(text)
    if not v then
      refuse(string.format("%s: parameter %s=%s: expected a number", script(), name, text))
    end
    return v
  elseif kind == "boolean" then
    if text == "true" or text == "1" then return true end
    if text == "false" or text == "0" then return false end
    refuse(string.format("%s: parameter %s=%s: expected true or false", script(), name, text))
  end
  return text
end

--- One vocabulary (docs/model.md): the physics names are canonical; the short names users
--- already type are aliases, on the command line and in bilayer.baseline's options alike.
bilayer.aliases = {c = "coverage", f = "frequency", e = "e_n", tn = "t_n",
                   e_heavy_heavy = "e_hh"}
local function canonical(name) return bilayer.aliases[name] or name end

--- The command-line text given for a canonical name, under it or an alias (both: an error, but
--- where bilayer resume's command line overrides a name the checkpoint saved under the other).
local function given_value(name)
  local found, as
  local keys = {}
  for k in pairs(bilayer._params or {}) do keys[#keys + 1] = k end
  table.sort(keys) -- a stable message when both are given
  local overrides = bilayer._param_overrides or {}
  for _, k in ipairs(keys) do
    local v = bilayer._params[k]
    if canonical(k) == name then
      if found and overrides[k] == overrides[as] then
        refuse(string.format("%s: parameter %s given twice (as %s= and %s=)", script(), name, as, k))
      end
      if not found or overrides[k] then found, as = v, k end
    end
  end
  return found, as
end

--- A copy of option table o with aliases replaced by their canonical names (both given: an
--- error at the caller's line).
function bilayer.canonical_options(fn, o)
  if type(o) ~= "table" then return o end
  local out = {}
  for k, v in pairs(o) do
    local c = type(k) == "string" and canonical(k) or k
    if out[c] ~= nil then
      bilayer.raise(string.format("%s: option %s given twice (as %s and an alias)", fn, c, c))
    end
    out[c] = v
  end
  return out
end

--- param("coverage", 0.2): the command-line value of coverage (or of an alias, c=) if given,
--- else 0.2. A scenario may declare an alias too: param("c", 0.2) answers coverage= as well.
--- Without a default (param("name")) the parameter is required, its value the text given.
function bilayer.param(name, default)
  if type(name) ~= "string" then error("param: the name must be a string", 2) end
  name = canonical(name)
  if not declared[name] then
    if checked then
      bilayer.raise(string.format("param '%s' declared after the first sim:run: declare " ..
                                  "parameters before running, so that a typo on the command " ..
                                  "line is caught before the run", name))
    end
    order[#order + 1] = name
  end
  declared[name] = true
  local given, as = given_value(name)
  if given == nil and default == nil then -- no default: the parameter must be given
    refuse(string.format("%s: parameter '%s' is required (param(\"%s\") has no default): give " ..
                         "%s=VALUE on the command line", script(), name, name, name))
  end
  if given == nil then return default end
  return convert(as, given, default) -- messages name the parameter as it was typed
end

--- Raises an error naming any command-line parameter the scenario never declared.
function bilayer.check_params()
  checked = true
  local unknown = {}
  for name in pairs(bilayer._params or {}) do
    if not declared[canonical(name)] then unknown[#unknown + 1] = name end
  end
  if #unknown == 0 then
    -- a sweep asks whether its tasks' parameters would be taken (bilayer.sweep's planning):
    -- they would, and nothing is run
    if bilayer._params_only() then
      io.stdout:write("bilayer: parameters taken\n")
      os.exit(0, true)
    end
    return
  end
  table.sort(unknown)
  local known = #order > 0 and table.concat(order, ", ") or "none"
  refuse(string.format("%s: unknown parameter '%s' (this scenario declares: %s, before its " ..
                       "first sim:run, where parameters are checked)", script(),
                       table.concat(unknown, "', '"), known))
end

--- The names and values of the parameters declared so far, for printing.
function bilayer.params_declared()
  local out = {}
  for _, name in ipairs(order) do out[#out + 1] = name end
  return out
end

-- require of a module that is nowhere: one line naming the module and where it was looked for
-- (Lua's own message lists every file tried, one a line: 15 lines for one typo).
local lua_require = require
function _G.require(name)
  if type(name) ~= "string" then
    error(string.format("bad argument #1 to 'require' (string expected, got %s)", type(name)), 2)
  end
  local found, value, where = pcall(lua_require, name)
  if found then return value, where end
  if type(value) == "string" and value:find("^module '.-' not found:") then
    error(string.format("module '%s' not found (package.path: %s; package.cpath: %s; LUA_PATH " ..
                        "and LUA_CPATH set them)", name, package.path, package.cpath), 2)
  end
  error(value, 0) -- the module's own error, where it happened
end
