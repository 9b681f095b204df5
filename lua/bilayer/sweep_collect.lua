-- SPDX-License-Identifier: GPL-3.0-or-later
-- sweep_collect.lua: `bilayer sweep collect DIR`: one results table per sweep: a row per point,
-- its parameters, every scalar of its tasks' summaries with the seeds combined (the mean, the
-- error from the spread of the seeds, and beside it the block error the summaries carry as
-- NAME_err), written as DIR/results.h5 (with provenance), .csv and .md, and the F and T_g
-- figures against the swept parameter.
local bilayer = ...

-- the scalars of a summary, flattened: {["light.F_h"] = 3.01, ...} (booleans as 0 and 1)
local function scalars(t, prefix, out)
  for k, v in pairs(t) do -- arrays (histograms, time series) are not scalars: they stay out
    local name = prefix .. tostring(k)
    if type(k) ~= "string" then -- an array's element
    elseif type(v) == "number" then out[name] = v
    elseif type(v) == "boolean" then out[name] = v and 1 or 0
    elseif type(v) == "table" and #v == 0 then scalars(v, name .. ".", out) end
  end
  return out
end

local function sorted_keys(set)
  local out = {}
  for k in pairs(set) do out[#out + 1] = k end
  table.sort(out)
  return out
end

-- the points of a manifest, each with its tasks' summaries (done ones only)
local function gather(m)
  local points, order = {}, {}
  for _, t in ipairs(m.tasks) do
    local p = points[t.point_index]
    if not p then
      p = {index = t.point_index, params = {}, summaries = {}, tasks = 0, walls = {}}
      for k, v in pairs(t.point) do if k ~= (m.seed_name or "seed") or m.seeds == 1 then p.params[k] = v end end
      points[t.point_index] = p
      order[#order + 1] = p
    end
    p.tasks = p.tasks + 1
    local state, marker = bilayer._task_state(t)
    local s = state == "done" and bilayer.load_table(bilayer._task_files(t.prefix).summary)
    if s then
      p.summaries[#p.summaries + 1] = scalars(s, "", {})
      p.walls[#p.walls + 1] = marker.wall
    end
  end
  return order
end

-- mean, error from the seeds' spread (nan for one seed), combined block error (nan if none)
local function combine(values, errs)
  local n, sum = #values, 0
  for _, v in ipairs(values) do sum = sum + v end
  local mean = n > 0 and sum / n or 0 / 0
  local var = 0
  for _, v in ipairs(values) do var = var + (v - mean) ^ 2 end
  local seed_err = n > 1 and math.sqrt(var / (n - 1) / n) or 0 / 0
  local block = 0 / 0
  if #errs == n and n > 0 then
    local s2 = 0
    for _, e in ipairs(errs) do s2 = s2 + e * e end
    block = math.sqrt(s2) / n
  end
  return mean, seed_err, block
end

local function number_text(v)
  if type(v) ~= "number" then return tostring(v) end
  if v ~= v then return "nan" end
  return math.type(v) == "integer" and tostring(v) or string.format("%.17g", v)
end

-- a parameter's value as a number for the table (booleans 0/1, text: nil)
local function param_number(v)
  if type(v) == "boolean" then return v and 1 or 0 end
  return tonumber(v)
end

--- bilayer._sweep_table(dir): the columns of DIR's results table ({name=, values= or text=})
--- and what made them: {columns=, params=, points=, quantities=}.
function bilayer._sweep_table(dir)
  local m = bilayer.load_table(dir .. "/manifest.lua")
    or bilayer.raise("sweep collect: no manifest in " .. dir)
  local points = gather(m)
  local pset, qset = {}, {}
  for _, p in ipairs(points) do
    for k in pairs(p.params) do pset[k] = true end
    for _, s in ipairs(p.summaries) do
      for k in pairs(s) do if not k:match("_err$") then qset[k] = true end end
    end
  end
  local params, quantities = sorted_keys(pset), sorted_keys(qset)
  local columns = {}
  for _, name in ipairs(params) do
    local nums, text, all_numbers = {}, {}, true
    for k, p in ipairs(points) do
      nums[k] = param_number(p.params[name])
      text[k] = p.params[name] == nil and "" or tostring(p.params[name])
      if nums[k] == nil then all_numbers = false end
    end
    columns[#columns + 1] = all_numbers and {name = name, values = nums} or {name = name, text = text}
  end
  local n_done, n_tasks, wall = {}, {}, {}
  for k, p in ipairs(points) do
    n_done[k], n_tasks[k] = #p.summaries, p.tasks
    local w = 0
    for _, x in ipairs(p.walls) do w = w + x end
    wall[k] = w
  end
  columns[#columns + 1] = {name = "tasks", values = n_tasks}
  columns[#columns + 1] = {name = "seeds_done", values = n_done}
  columns[#columns + 1] = {name = "wall_s", values = wall}
  for _, name in ipairs(quantities) do
    local mean, seed, block = {}, {}, {}
    for k, p in ipairs(points) do
      local values, errs = {}, {}
      for _, s in ipairs(p.summaries) do
        if s[name] then values[#values + 1] = s[name] end
        -- NAME_err, or for a mean NAME_mean its NAME_err (temperature_mean, temperature_err)
        local e = s[name .. "_err"] or s[name:gsub("_mean$", "") .. "_err"]
        if e then errs[#errs + 1] = e end
      end
      mean[k], seed[k], block[k] = combine(values, errs)
    end
    columns[#columns + 1] = {name = name, values = mean}
    columns[#columns + 1] = {name = name .. "_seed_err", values = seed}
    columns[#columns + 1] = {name = name .. "_err", values = block}
  end
  return {columns = columns, params = params, points = points, quantities = quantities,
          manifest = m}
end

local function write_csv(path, columns, nrows)
  local lines, head = {}, {}
  for k, c in ipairs(columns) do head[k] = c.name end
  lines[1] = table.concat(head, ",")
  for r = 1, nrows do
    local row = {}
    for k, c in ipairs(columns) do
      row[k] = c.text and string.format("%q", c.text[r]) or number_text(c.values[r])
    end
    lines[#lines + 1] = table.concat(row, ",")
  end
  local f = assert(io.open(path, "w"))
  f:write(table.concat(lines, "\n"), "\n")
  f:close()
end

local function cell(col, name, r)
  local c = col[name]
  if not c then return "-" end
  if c.text then return c.text[r] end
  local v = c.values[r]
  if v ~= v then return "-" end
  return string.format("%.6g", v)
end

-- the markdown table: parameters, seeds, and F and T_g (mean +- seed spread [block error])
local function write_markdown(path, t, nrows)
  local col = {}
  for _, c in ipairs(t.columns) do col[c.name] = c end
  local shown = {}
  for _, q in ipairs(t.quantities) do
    if q:match("F_h$") or q:match("temperature_mean$") then shown[#shown + 1] = q end
  end
  if #shown == 0 then shown = {table.unpack(t.quantities, 1, math.min(6, #t.quantities))} end
  local head = {}
  for _, p in ipairs(t.params) do head[#head + 1] = p end
  head[#head + 1] = "seeds"
  for _, q in ipairs(shown) do head[#head + 1] = q end
  local lines = {"| " .. table.concat(head, " | ") .. " |",
                 "|" .. string.rep(" --- |", #head)}
  for r = 1, nrows do
    local row = {}
    for _, p in ipairs(t.params) do row[#row + 1] = cell(col, p, r) end
    row[#row + 1] = cell(col, "seeds_done", r) .. " / " .. cell(col, "tasks", r)
    for _, q in ipairs(shown) do
      row[#row + 1] = string.format("%s +- %s [%s]", cell(col, q, r), cell(col, q .. "_seed_err", r),
                                    cell(col, q .. "_err", r))
    end
    lines[#lines + 1] = "| " .. table.concat(row, " | ") .. " |"
  end
  local m = t.manifest
  lines[#lines + 1] = ""
  lines[#lines + 1] = string.format("%s, %s, %d task(s); mean +- the error from the spread of " ..
                                    "the seeds [the block error of the runs combined]; every " ..
                                    "column in results.csv and results.h5.", m.scenario,
                                    m.version, #m.tasks)
  local f = assert(io.open(path, "w"))
  f:write(table.concat(lines, "\n"), "\n")
  f:close()
end

-- F and T_g against the first parameter that varies, a curve per value of the others
local function figures(dir, t, nrows)
  local col = {}
  for _, c in ipairs(t.columns) do col[c.name] = c end
  local x, others = nil, {}
  for _, p in ipairs(t.params) do
    local c, varies = col[p], false
    for r = 2, nrows do
      local a, b = c.values and c.values[r] or c.text[r], c.values and c.values[1] or c.text[1]
      if a ~= b then varies = true end
    end
    if varies and not x and c.values then x = p elseif varies then others[#others + 1] = p end
  end
  if not x then return end
  local made = {}
  for _, fig in ipairs{{"F_h$", "flatness", "flatness F = <v^4>/<v^2>^2 (vx, vy)"},
                       {"temperature_mean$", "temperature", "granular temperature T_g (J)"}} do
    local curves, script = {}, {"set terminal pngcairo size 900,650 noenhanced", "set grid",
                                "set key top left", "set xlabel '" .. x .. "'",
                                "set ylabel '" .. fig[3] .. "'", "set format y '%.3g'",
                                "set output '" .. dir .. "/" .. fig[2] .. ".png'"}
    for _, q in ipairs(t.quantities) do
      if q:match(fig[1]) then
        local groups, names = {}, {}
        for r = 1, nrows do
          local label = {}
          for _, o in ipairs(others) do label[#label + 1] = o .. "=" .. cell(col, o, r) end
          local g = table.concat(label, " ")
          if not groups[g] then groups[g] = {}; names[#names + 1] = g end
          local err = col[q .. "_seed_err"].values[r]
          if err ~= err then err = col[q .. "_err"].values[r] end
          if col[q].values[r] == col[q].values[r] then
            table.insert(groups[g], {col[x].values[r], col[q].values[r], err == err and err or 0})
          end
        end
        for _, g in ipairs(names) do
          table.sort(groups[g], function(a, b) return a[1] < b[1] end)
          local k = #curves + 1
          if #groups[g] > 0 then
            script[#script + 1] = bilayer.gnuplot_data("D" .. k, groups[g])
            curves[k] = string.format("$D%d u 1:2:3 w yerrorlines pt 7 t '%s%s'", k, q,
                                      g ~= "" and (", " .. g) or "")
          end
        end
      end
    end
    if #curves > 0 then
      script[#script + 1] = "plot " .. table.concat(curves, ", ")
      bilayer.gnuplot(table.concat(script, "\n") .. "\n")
      made[#made + 1] = dir .. "/" .. fig[2] .. ".png"
    end
  end
  return made
end

--- bilayer.sweep_collect(dir): writes DIR/results.h5 (the columns under /table, provenance
--- as attributes), results.csv, results.md and the figures; returns the table.
function bilayer.sweep_collect(dir)
  local t = bilayer._sweep_table(dir)
  local nrows, m = #t.points, t.manifest
  local params = {}
  for _, p in ipairs(t.points) do
    local kv = {}
    for _, k in ipairs(t.params) do kv[#kv + 1] = k .. "=" .. tostring(p.params[k]) end
    params[#params + 1] = table.concat(kv, " ")
  end
  bilayer.write_table(dir .. "/results.h5", t.columns,
                      {bilayer_version = m.version, scenario = m.scenario,
                       scenario_text = m.scenario_text, args = table.concat(m.args, " "),
                       seeds = tostring(m.seeds), parameters = table.concat(params, "\n"),
                       collected = os.date("!%Y-%m-%dT%H:%M:%SZ")})
  write_csv(dir .. "/results.csv", t.columns, nrows)
  write_markdown(dir .. "/results.md", t, nrows)
  local made = figures(dir, t, nrows) or {}
  local done, total = 0, 0
  for _, p in ipairs(t.points) do done, total = done + #p.summaries, total + p.tasks end
  print(string.format("collected %s: %d point(s), %d of %d task(s) done; wrote results.h5, " ..
                      "results.csv, results.md%s", dir, nrows, done, total,
                      #made > 0 and (", " .. table.concat(made, ", ")) or ""))
  return t
end
