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

local function convert(name, text, default)
  local kind = type(default)
  if kind == "number" then
    local v = tonumber(text)
    if not v then
      error(string.format("%s: parameter %s=%s: expected a number", script(), name, text), 0)
    end
    return v
  elseif kind == "boolean" then
    if text == "true" or text == "1" then return true end
    if text == "false" or text == "0" then return false end
    error(string.format("%s: parameter %s=%s: expected true or false", script(), name, text), 0)
  end
  return text
end

--- param("c", 0.2): the command-line value of c if given, else 0.2.
function bilayer.param(name, default)
  if type(name) ~= "string" then error("param: the name must be a string", 2) end
  if not declared[name] then
    if checked then
      bilayer.raise(string.format("param '%s' declared after the first sim:run: declare " ..
                                  "parameters before running, so that a typo on the command " ..
                                  "line is caught before the run", name))
    end
    order[#order + 1] = name
  end
  declared[name] = true
  local given = (bilayer._params or {})[name]
  if given == nil then return default end
  return convert(name, given, default)
end

--- Raises an error naming any command-line parameter the scenario never declared.
function bilayer.check_params()
  checked = true
  local unknown = {}
  for name in pairs(bilayer._params or {}) do
    if not declared[name] then unknown[#unknown + 1] = name end
  end
  if #unknown == 0 then return end
  table.sort(unknown)
  local known = #order > 0 and table.concat(order, ", ") or "none"
  error(string.format("%s: unknown parameter '%s' (this scenario declares: %s)", script(),
                      table.concat(unknown, "', '"), known), 0)
end

--- The names and values of the parameters declared so far, for printing.
function bilayer.params_declared()
  local out = {}
  for _, name in ipairs(order) do out[#out + 1] = name end
  return out
end
