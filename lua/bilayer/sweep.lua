-- SPDX-License-Identifier: GPL-3.0-or-later
-- sweep.lua: sweeps of independent points run side by side (one bilayer process per point,
-- `jobs` at a time), the small table files the points leave for the sweep to collect, and
-- figures drawn with gnuplot.
local bilayer = ...

local function serialize(v, indent, out)
  local t = type(v)
  if t == "number" then
    if v ~= v then out[#out + 1] = "0/0"
    elseif v == math.huge then out[#out + 1] = "math.huge"
    elseif v == -math.huge then out[#out + 1] = "-math.huge"
    elseif math.type(v) == "integer" then out[#out + 1] = tostring(v)
    else out[#out + 1] = string.format("%.17g", v) end
  elseif t == "string" then out[#out + 1] = string.format("%q", v)
  elseif t == "boolean" then out[#out + 1] = tostring(v)
  elseif t == "table" then
    out[#out + 1] = "{"
    local n = #v
    for i = 1, n do serialize(v[i], indent, out); out[#out + 1] = "," end
    local keys = {}
    for k in pairs(v) do
      if type(k) == "string" then keys[#keys + 1] = k end
    end
    table.sort(keys)
    for _, k in ipairs(keys) do
      out[#out + 1] = "\n" .. indent .. string.format("[%q]=", k)
      serialize(v[k], indent .. " ", out)
      out[#out + 1] = ","
    end
    out[#out + 1] = "}"
  else
    out[#out + 1] = "nil"  -- functions, userdata: not data
  end
end

--- bilayer.save_table(path, t): writes a table of numbers, strings, booleans and tables as a Lua
--- file that `dofile(path)` returns (written aside and renamed: never half written).
function bilayer.save_table(path, t)
  local out = {"return "}
  serialize(t, " ", out)
  local f = assert(io.open(path .. ".tmp", "w"))
  f:write(table.concat(out), "\n")
  f:close()
  assert(os.rename(path .. ".tmp", path))
end

local function quiet_mkdir(dir)
  os.execute("mkdir -p '" .. dir:gsub("'", "'\\''") .. "'")
end
bilayer.mkdir = quiet_mkdir

--- results = bilayer.sweep{scenario=, points={{name=value...}...}, dir=, jobs=2, args={...},
---   stem=function(point) -> string, cost=function(point) -> number}
--- Runs `bilayer scenario SCENARIO name=value ... output=DIR/STEM.h5 summary=DIR/STEM.lua`
--- for every point, `jobs` at a time (the costliest first, so the cores finish together), each
--- with its log in DIR/STEM.log. Returns, in the points' order, {point=, stem=, file=, status=,
--- wall=, summary=} (summary: the table the point saved, nil when it failed). A failed point is
--- reported with the end of its log and does not stop the others.
local sweep_options = {scenario = "string", points = "table", dir = "string", jobs = "count",
                       args = "table", stem = "function", cost = "function"}

function bilayer.sweep(o)
  o = bilayer.check_options("bilayer.sweep", o, sweep_options, {"scenario", "points", "dir"})
  local jobs = o.jobs or 2
  quiet_mkdir(o.dir)
  local order, results = {}, {}
  for k, p in ipairs(o.points) do
    local stem = o.stem and o.stem(p) or ("point" .. k)
    results[k] = {point = p, stem = stem, file = o.dir .. "/" .. stem .. ".h5"}
    order[k] = k
  end
  if o.cost then
    table.sort(order, function(a, b) return o.cost(o.points[a]) > o.cost(o.points[b]) end)
  end
  local running, next_job, done = {}, 1, 0
  local function start(k)
    local r = results[k]
    local args = {"scenario", o.scenario}
    local keys = {}
    for key in pairs(r.point) do keys[#keys + 1] = key end
    table.sort(keys)
    for _, key in ipairs(keys) do args[#args + 1] = key .. "=" .. tostring(r.point[key]) end
    for _, a in ipairs(o.args or {}) do args[#args + 1] = a end
    args[#args + 1] = "output=" .. r.file
    args[#args + 1] = "summary=" .. o.dir .. "/" .. r.stem .. ".lua"
    args[#args + 1] = "overwrite=true"
    os.remove(o.dir .. "/" .. r.stem .. ".lua")
    r.started = bilayer.clock()
    running[bilayer.spawn(args, {log = o.dir .. "/" .. r.stem .. ".log"})] = k
  end
  while next_job <= #order and next_job <= jobs do start(order[next_job]); next_job = next_job + 1 end
  while next(running) do
    local pid, status = bilayer.wait()
    if not pid then break end
    local k = running[pid]
    if k then
      running[pid] = nil
      local r = results[k]
      r.status, r.wall = status, bilayer.clock() - r.started
      local ok, s = pcall(dofile, o.dir .. "/" .. r.stem .. ".lua")
      r.summary = ok and status == 0 and s or nil
      done = done + 1
      if r.summary then
        print(string.format("  [%d/%d] %s: %.0f s", done, #order, r.stem, r.wall))
      else
        local log = io.open(o.dir .. "/" .. r.stem .. ".log")
        local text = log and log:read("a") or ""
        if log then log:close() end
        print(string.format("  [%d/%d] %s FAILED (status %d): %s", done, #order, r.stem, status,
                            text:sub(-400)))
      end
      if next_job <= #order then start(order[next_job]); next_job = next_job + 1 end
    end
  end
  return results
end

--- bilayer.gnuplot(script): runs gnuplot on a script (data inline, `$D << EOD` blocks); an error
--- if gnuplot fails.
function bilayer.gnuplot(script)
  local gp = assert(io.popen("gnuplot 2>&1", "w"))
  gp:write(script)
  local ok, _, code = gp:close()
  if not ok then bilayer.raise("gnuplot failed (status " .. tostring(code) .. ")") end
end

--- The inline data block `name` for gnuplot from rows of numbers.
function bilayer.gnuplot_data(name, rows)
  local out = {"$" .. name .. " << EOD"}
  for _, row in ipairs(rows) do
    local cells = {}
    for i, v in ipairs(row) do cells[i] = string.format("%.8g", v) end
    out[#out + 1] = table.concat(cells, " ")
  end
  out[#out + 1] = "EOD\n"
  return table.concat(out, "\n")
end
