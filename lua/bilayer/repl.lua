-- SPDX-License-Identifier: GPL-3.0-or-later
-- repl.lua: what the prompt (bilayer -i) adds to Lua: values printed readably (tables, and a
-- one-paragraph summary of bilayer objects), help(x) from the declarations of api.lua, and the
-- candidates for tab completion.
local bilayer = ...

local function type_name(v)
  local mt = getmetatable(v)
  return type(mt) == "table" and rawget(mt, "__name") or nil
end

local function mm(x) return string.format("%.4g mm", x * 1e3) end

local summaries = {}

summaries["bilayer.sim"] = function(sim)
  if not pcall(function() return sim.n end) then return "bilayer.sim (closed)" end
  local parts = {}
  for _, s in ipairs(sim:all_species()) do parts[#parts + 1] = string.format("%s %d", s.name, s:count()) end
  local box = sim.box
  local plate = sim.plate_object
  return string.format("bilayer.sim: %d particles (%s), box %s x %s, dt = %g s, t = %.6g s " ..
                       "(step %d), %d thread(s); plate Gamma %.4g at %.4g Hz, height %s",
                       sim.n, #parts > 0 and table.concat(parts, ", ") or "no species",
                       mm(box[1]), mm(box[2]), sim.dt, sim.time, sim.step, sim.threads,
                       plate.gamma_now, plate.frequency_now, mm(plate.height))
end

summaries["bilayer.species"] = function(s)
  return string.format("species '%s' (index %d): %d particles, mass %.4g kg, radius %s",
                       s.name, s.index, s:count(), s.mass, mm(s.radius))
end

summaries["bilayer.plate"] = function(p)
  return string.format("plate: Gamma %.4g (target %.4g), f %.4g Hz (target %.4g), amplitude %s, " ..
                       "height %s, velocity %.4g m/s, ramp_time %.4g s", p.gamma_now, p.gamma,
                       p.frequency_now, p.frequency, mm(p.amplitude), mm(p.height), p.velocity,
                       p.ramp_time)
end

summaries["bilayer.particle"] = function(p)
  local r, v, w = p.position, p.velocity, p.spin
  return string.format("particle %d (%s%s): position (%.6g, %.6g, %.6g) m, velocity (%.4g, " ..
                       "%.4g, %.4g) m/s, spin (%.4g, %.4g, %.4g) rad/s", p.index, p.species.name,
                       p.glued and ", glued" or "", r[1], r[2], r[3], v[1], v[2], v[3], w[1],
                       w[2], w[3])
end

summaries["bilayer.observer"] = function(o)
  local ok, r = pcall(o.result, o)
  local keys = {}
  if ok then for k in pairs(r) do keys[#keys + 1] = tostring(k) end end
  table.sort(keys)
  return string.format("observer '%s': result fields %s", o.name,
                       ok and table.concat(keys, ", ") or "(" .. tostring(r) .. ")")
end

local function is_identifier(k)
  return type(k) == "string" and k:match("^[%a_][%w_]*$") ~= nil
end

local function pretty(v, depth, seen)
  local tn = type_name(v)
  if tn and summaries[tn] then
    local ok, s = pcall(summaries[tn], v)
    return ok and s or tostring(v)
  end
  if type(v) == "string" then return string.format("%q", v) end
  if type(v) ~= "table" then return tostring(v) end
  if seen[v] then return "<cycle>" end
  if depth > 2 then return "{...}" end
  seen[v] = true
  local items, n, shown = {}, #v, 0
  for i = 1, math.min(n, 12) do items[#items + 1] = pretty(v[i], depth + 1, seen) end
  if n > 12 then items[#items + 1] = string.format("... (%d items)", n) end
  local keys = {}
  for k in pairs(v) do
    if not (math.type(k) == "integer" and k >= 1 and k <= n) then keys[#keys + 1] = k end
  end
  table.sort(keys, function(a, b) return tostring(a) < tostring(b) end)
  for _, k in ipairs(keys) do
    shown = shown + 1
    if shown > 20 then items[#items + 1] = string.format("... (%d keys)", #keys) break end
    local name = is_identifier(k) and k or "[" .. pretty(k, depth + 1, seen) .. "]"
    items[#items + 1] = name .. " = " .. pretty(v[k], depth + 1, seen)
  end
  seen[v] = nil
  return "{" .. table.concat(items, ", ") .. "}"
end

--- A readable one-line (or one-paragraph) form of any value: tables and bilayer objects.
function bilayer.pretty(v) return pretty(v, 0, {}) end

-- ---- help ----

-- The entry a value or a name stands for: a function of the module or a method of a type is
-- found by identity; "sim:run", "run", "bilayer.sim" by name.
local function find_entries(x)
  local tn = type_name(x)
  if tn then return bilayer.api_type(tn) end
  if type(x) == "string" then
    if bilayer.api_type(x) then return bilayer.api_type(x) end
    local short = {sim = "bilayer.sim", species = "bilayer.species", plate = "bilayer.plate",
                   particle = "bilayer.particle", observer = "bilayer.observer"}
    if short[x] then return bilayer.api_type(short[x]) end
    local found = {}
    for _, t in ipairs(bilayer.api) do
      for _, e in ipairs(t.entries) do
        if e.name == x or e.sig:match("^[%w_.:]+") == x then found[#found + 1] = e end
      end
    end
    return #found > 0 and {entries = found} or nil
  end
  if type(x) == "function" then
    for name, f in pairs(bilayer) do
      if f == x then return find_entries(name) end
    end
    for _, t in ipairs(bilayer.api) do
      local mt = debug.getregistry()[t.type]
      local methods = type(mt) == "table" and rawget(mt, "methods")
      for name, f in pairs(methods or {}) do
        if f == x then return find_entries(name) end
      end
    end
  end
end

local function print_entry(e) print(string.format("  %s\n      %s", e.sig, e.doc)) end

--- help(): the overview; help(x): the declarations of a bilayer object's type, of a function,
--- or of a name ("sim:run", "run", "plate").
function bilayer.help(x)
  if x == nil then
    print("bilayer " .. bilayer.version .. ": help(x) for x a simulation, species, plate, " ..
          "particle, observer, a function or a name (\"sim:run\").")
    for _, t in ipairs(bilayer.api) do
      local names = {}
      for _, e in ipairs(t.entries) do names[#names + 1] = e.name end
      print(string.format("  %-17s %s", t.type, table.concat(names, " ")))
    end
    print("Values typed at the prompt are printed; Tab completes names, fields and methods; " ..
          "Ctrl-C stops the running code, Ctrl-D quits.")
    return
  end
  local t = find_entries(x)
  if not t then
    print("help: nothing declared for " .. pretty(x, 0, {}) .. " (help() lists what is)")
    return
  end
  if t.title then print(t.type .. ": " .. t.title) end
  for _, e in ipairs(t.entries) do print_entry(e) end
end

-- ---- completion ----

-- The value of a dotted name ("sim.plate_object") from the globals, without calling anything
-- but __index of bilayer objects (which only reads).
local function resolve(path)
  local v = _G
  for part in path:gmatch("[^.:]+") do
    if type(v) == "table" then v = rawget(v, part)
    elseif type_name(v) then
      local ok, r = pcall(function() return v[part] end)
      v = ok and r or nil
    else return nil end
    if v == nil then return nil end
  end
  return v
end

--- Candidates for the word being typed at the prompt ("sim:ru", "bilayer.ba", "pri"): full
--- words to put in its place, sorted.
function bilayer.complete(word)
  local prefix, sep, partial = word:match("^(.-)([.:])([%w_]*)$")
  local out, names = {}, {}
  if not prefix then
    partial, prefix, sep = word, nil, nil
    for k in pairs(_G) do if type(k) == "string" then names[#names + 1] = k end end
    for _, kw in ipairs{"and", "break", "do", "else", "elseif", "end", "false", "for",
                        "function", "goto", "if", "in", "local", "nil", "not", "or", "repeat",
                        "return", "then", "true", "until", "while"} do
      names[#names + 1] = kw
    end
  else
    local v = resolve(prefix)
    local tn = type_name(v)
    if tn and bilayer.api_type(tn) then
      for _, e in ipairs(bilayer.api_type(tn).entries) do
        if (sep == ":") == (e.kind == "method") then names[#names + 1] = e.name end
      end
    elseif type(v) == "table" then
      for k, x in pairs(v) do
        if is_identifier(k) and (sep == "." or type(x) == "function") then names[#names + 1] = k end
      end
    end
  end
  table.sort(names)
  local last
  for _, k in ipairs(names) do
    if k ~= last and k:sub(1, #partial) == partial then
      out[#out + 1] = prefix and (prefix .. sep .. k) or k
    end
    last = k
  end
  return out
end
