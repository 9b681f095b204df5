-- paper/glued.lua: claim 4: the heavy particles glued to the plate (moving rigidly with it, not
-- integrated) against the free heavy layer, at c = 0.2: F of the light layer and its velocity
-- distribution on a log scale. checks=true adds glued runs with another seed and with
-- mu = 0 and 1 (the paper gives F = 2.9 glued; these test how robust our value is).
--   bilayer scenario paper/glued.lua [c=0.2] [checks=true] [time=8] [transient=2] [jobs=2]
--     [dir=results/paper] [figures=docs/reproduction]
local o = bilayer.paper_options()
local c = param("c", 0.2)
local checks = param("checks", true)
local points = {{glued = true, c = c}, {glued = false, c = c}}
if checks then
  points[#points + 1] = {glued = true, c = c, seed = o.seed + 1}
  points[#points + 1] = {glued = true, c = c, mu = 0}
  points[#points + 1] = {glued = true, c = c, mu = 1}
end
local function label(p)
  return (p.glued and "glued" or "free") .. (p.seed and p.seed ~= o.seed and (", seed " .. p.seed) or "") ..
         (p.mu and string.format(", mu = %g", p.mu) or "")
end
local results = bilayer.paper_points(o, "glued", points, function(p)
  return label(p):gsub("[ ,=]+", "_") end)
bilayer.write_text(o.figures .. "/glued.md", bilayer.layers_table(results, "heavy layer", label))
local script = {"set terminal pngcairo size 900,650 noenhanced", "set grid", "set logscale y",
                "set xlabel 'v / v0 (vx, vy pooled)'", "set ylabel 'P(v / v0)'",
                "set xrange [-5:5]", "set yrange [1e-5:1]",
                "set output '" .. o.figures .. "/glued_distributions.png'"}
local plots = {}
for k, r in ipairs(results) do
  local s = r.summary
  if s and not r.point.mu and (not r.point.seed or r.point.seed == o.seed) then
    local rows = {}
    for i = 1, #s.light.x_h do
      if s.light.p_h[i] > 0 then rows[#rows + 1] = {s.light.x_h[i], s.light.p_h[i]} end
    end
    script[#script + 1] = bilayer.gnuplot_data("P" .. k, rows)
    plots[#plots + 1] = string.format("$P%d u 1:2 w l lw 2 t 'heavy %s: F = %.3f +- %.3f'", k,
                                      r.point.glued and "glued" or "free", s.light.F_h,
                                      s.light.F_h_err)
  end
end
plots[#plots + 1] = "exp(-x*x/2)/sqrt(2*pi) w l dt 2 lc rgb 'magenta' t 'Gaussian'"
script[#script + 1] = "plot " .. table.concat(plots, ", ")
bilayer.gnuplot(table.concat(script, "\n") .. "\n")
print("wrote " .. o.figures .. "/glued_distributions.png")
