-- SPDX-License-Identifier: GPL-3.0-or-later
-- paper_report.lua: what the scenarios of scenarios/paper share: their common parameters, a
-- sweep of paper/point.lua over one parameter, the results table (markdown) and the figures of
-- F and T_g against the swept parameter.
local bilayer = ...

--- The parameters every paper scenario takes: dir= (HDF5 files, logs), figures= (PNG and the
--- markdown tables of docs/reproduction), jobs= (points run side by side), time=, transient=
--- (simulated seconds of each point, the transient unmeasured), seed=.
--- `defaults` may change the defaults of time= and transient=.
function bilayer.paper_options(defaults)
  defaults = bilayer.check_options("bilayer.paper_options", defaults,
                                   {time = "positive", transient = "nonnegative"})
  local o = {dir = bilayer.param("dir", "results/paper"),
             figures = bilayer.param("figures", "docs/reproduction"),
             jobs = bilayer.param("jobs", 2),
             time = bilayer.param("time", defaults.time or 8),
             transient = bilayer.param("transient", defaults.transient or 2),
             seed = bilayer.param("seed", 1)}
  bilayer.mkdir(o.dir)
  bilayer.mkdir(o.figures)
  return o
end

--- The numbers of a comma-separated parameter ("0.1,0.2,0.4"; a single number works too).
function bilayer.numbers(text)
  local out = {}
  for v in tostring(text):gmatch("[^,]+") do
    out[#out + 1] = tonumber(v) or bilayer.raise("not a number in the list '" .. tostring(text) .. "': " .. v)
  end
  return out
end

local function fmt_value(v, err, digits)
  digits = digits or 3
  if v == nil or v ~= v then return "-" end
  if err == nil or err ~= err then return string.format("%." .. digits .. "f", v) end
  return string.format("%." .. digits .. "f +- %." .. digits .. "f", v, err)
end
bilayer.fmt_value = fmt_value

--- Runs paper/point.lua at every point (tables of its parameters; time, transient and seed
--- from o unless a point sets them) in o.dir/<name>/, o.jobs at a time; returns the results
--- of bilayer.sweep. Particle count sets the order (the costliest first).
local point_options = {dir = "string", figures = "string", jobs = "count", time = "positive",
                       transient = "nonnegative", seed = "seed"}

function bilayer.paper_points(o, name, points, stem)
  bilayer.check_options("bilayer.paper_points", o, point_options,
                        {"dir", "jobs", "time", "transient", "seed"})
  if type(points) ~= "table" then
    bilayer.raise("bilayer.paper_points: points must be a list of tables (got " .. type(points) .. ")")
  end
  for _, p in ipairs(points) do
    p.time = p.time or o.time
    p.transient = p.transient or o.transient
    p.seed = p.seed or o.seed
  end
  print(string.format("%s: %d point(s), %g s simulated each (%g s transient), %d at a time",
                      name, #points, o.time, o.transient, o.jobs))
  local t0 = bilayer.clock()
  local results = bilayer.sweep{scenario = "paper/point.lua", dir = o.dir .. "/" .. name,
                                points = points, jobs = o.jobs, stem = stem,
                                cost = function(p)
                                  local n = (p.nx or 50) * (p.ny or 50)
                                  return (n + 2519 * (p.c or 0.2) * n / 2500) * p.time /
                                         (p.glued and 5 or 1)
                                end}
  print(string.format("%s: done in %.0f s of wall time", name, bilayer.clock() - t0))
  return results
end

--- results = bilayer.paper_sweep{name=, values=, point=function(v) -> point, stem=fmt,
---   column=, cell=fmt, xlabel=, title=, x=function(point) -> number, extra=}: the one-parameter
---   sweeps of scenarios/paper/ in one call: the values parameter (param "values", default
---   `values`), a point per value, the runs (paper_points), the markdown table
---   (FIGURES/NAME.md) and the F and T_g figures (FIGURES/NAME_*.png). o = paper_options(o.options).
function bilayer.paper_sweep(s)
  local o = bilayer.paper_options(s.options)
  local points = {}
  for _, v in ipairs(bilayer.numbers(bilayer.param("values", s.values))) do
    points[#points + 1] = s.point(v)
  end
  local results = bilayer.paper_points(o, s.name, points, s.stem)
  bilayer.write_text(o.figures .. "/" .. s.name .. ".md", bilayer.layers_table(results, s.column, s.cell))
  bilayer.sweep_figures(o.figures .. "/" .. s.name, s.xlabel, {{title = s.title, results = results}},
                        s.x, s.extra)
  return results, o
end

--- Markdown table of the layers' F and T_g at each point, x the swept parameter's column.
function bilayer.layers_table(results, xname, xvalue)
  local lines = {string.format("| %s | light F (vx, vy) | light F_z | heavy F (vx, vy) | heavy F_z | " ..
                               "light T_g (J) | sample times | simulated (s) | wall (s) |", xname),
                 "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"}
  for _, r in ipairs(results) do
    local s = r.summary
    if s then
      local l, h = s.light, s.heavy
      lines[#lines + 1] = string.format("| %s | %s | %s | %s | %s | %.4g +- %.2g | %d | %g | %.0f |",
        xvalue(r.point), fmt_value(l.F_h, l.F_h_err), fmt_value(l.F_z, l.F_z_err, 2),
        fmt_value(h.F_h, h.F_h_err, 2), fmt_value(h.F_z, h.F_z_err, 2), l.temperature_mean,
        l.temperature_err, l.samples, s.parameters.time - s.parameters.transient, s.wall)
    else
      lines[#lines + 1] = string.format("| %s | failed (status %s) | | | | | | | |",
                                        xvalue(r.point), tostring(r.status))
    end
  end
  return table.concat(lines, "\n") .. "\n"
end

--- Writes text to path (the markdown fragments of docs/reproduction).
function bilayer.write_text(path, text)
  if bilayer.planning() then return end -- a study being planned writes no report yet
  local f = assert(io.open(path, "w"))
  f:write(text)
  f:close()
  print("wrote " .. path)
end

--- Two figures, PREFIX_flatness.png (light F with error bars, F = 3 dashed, and any `band`)
--- and PREFIX_temperature.png (light T_g), against the swept parameter. curves: {{title=,
--- results=}...}; x(point) gives the abscissa; extra: gnuplot commands before the plots.
function bilayer.sweep_figures(prefix, xlabel, curves, x, extra)
  local script = {"set terminal pngcairo size 900,650 noenhanced", "set grid", "set key top left",
                  "set xlabel '" .. xlabel .. "'", extra or ""}
  local plots_f, plots_t = {}, {}
  for k, curve in ipairs(curves) do
    bilayer.check_options("bilayer.sweep_figures: curve " .. k, curve,
                          {title = "string", results = "table"}, {"title", "results"})
    local rows_f, rows_t = {}, {}
    for _, r in ipairs(curve.results) do
      if r.summary then
        local l = r.summary.light
        rows_f[#rows_f + 1] = {x(r.point), l.F_h, l.F_h_err}
        rows_t[#rows_t + 1] = {x(r.point), l.temperature_mean, l.temperature_err}
      end
    end
    table.sort(rows_f, function(a, b) return a[1] < b[1] end)
    table.sort(rows_t, function(a, b) return a[1] < b[1] end)
    script[#script + 1] = bilayer.gnuplot_data("F" .. k, rows_f) .. bilayer.gnuplot_data("T" .. k, rows_t)
    plots_f[#plots_f + 1] = string.format("$F%d u 1:2:3 w yerrorlines pt 7 t '%s'", k, curve.title)
    plots_t[#plots_t + 1] = string.format("$T%d u 1:2:3 w yerrorlines pt 7 t '%s'", k, curve.title)
  end
  script[#script + 1] = "set output '" .. prefix .. "_flatness.png'"
  script[#script + 1] = "set ylabel 'flatness F = <v^4>/<v^2>^2 of vx, vy (light layer)'"
  script[#script + 1] = "plot " .. table.concat(plots_f, ", ") .. ", 3 w l dt 2 lc rgb 'black' t 'Gaussian'"
  script[#script + 1] = "set output '" .. prefix .. "_temperature.png'"
  script[#script + 1] = "set format y '%.2g'\nset ylabel 'granular temperature T_g of the light layer (J)'"
  script[#script + 1] = "plot " .. table.concat(plots_t, ", ")
  bilayer.gnuplot(table.concat(script, "\n") .. "\n")
  if bilayer.planning() then return end
  print("wrote " .. prefix .. "_flatness.png, " .. prefix .. "_temperature.png")
end

--- PATH: the light layer's horizontal velocity distributions of several points on a log scale
--- against the unit Gaussian (Fig. 2 style). curves: {{title=, layer=summary.light}...}.
function bilayer.distributions_figure(path, curves)
  local script = {"set terminal pngcairo size 900,650 noenhanced", "set grid", "set logscale y",
                  "set xlabel 'v / v0 (vx, vy pooled; v0 = sqrt(<vx^2>))'",
                  "set ylabel 'P(v / v0)'", "set xrange [-5:5]", "set yrange [1e-5:1]",
                  "set output '" .. path .. "'"}
  local plots = {}
  for k, c in ipairs(curves) do
    bilayer.check_options("bilayer.distributions_figure: curve " .. k, c,
                          {title = "string", layer = "table"}, {"title", "layer"})
    local rows = {}
    for i = 1, #c.layer.x_h do
      if c.layer.p_h[i] > 0 then rows[#rows + 1] = {c.layer.x_h[i], c.layer.p_h[i]} end
    end
    script[#script + 1] = bilayer.gnuplot_data("P" .. k, rows)
    plots[#plots + 1] = string.format("$P%d u 1:2 w l lw 2 t '%s'", k, c.title)
  end
  plots[#plots + 1] = "exp(-x*x/2)/sqrt(2*pi) w l dt 2 lc rgb 'magenta' t 'Gaussian'"
  script[#script + 1] = "plot " .. table.concat(plots, ", ")
  bilayer.gnuplot(table.concat(script, "\n") .. "\n")
  if bilayer.planning() then return end
  print("wrote " .. path)
end
