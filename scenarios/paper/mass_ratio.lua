-- paper/mass_ratio.lua: claim 3 (the paper's Fig. 4): the light layer's F against the mass
-- ratio M/m at c = 0.2 and c = 0.4, the experimental ratio 0.2476 marked.
--   bilayer scenario paper/mass_ratio.lua [values=0.1,0.2476,0.5,1] [coverages=0.2,0.4]
--     [time=8] [transient=2] [jobs=2] [dir=results/paper] [figures=docs/reproduction]
local o = bilayer.paper_options()
local values = param("values", "0.1,0.2476,0.5,1")
local coverages = param("coverages", "0.2,0.4")
local points, by_c = {}, {}
for _, c in ipairs(bilayer.numbers(coverages)) do
  for _, v in ipairs(bilayer.numbers(values)) do
    points[#points + 1] = {c = c, mass_ratio = v}
  end
end
local results = bilayer.paper_points(o, "mass_ratio", points, function(p)
  return string.format("c%.2f_ratio%.4f", p.c, p.mass_ratio) end)
local curves, order = {}, {}
for _, r in ipairs(results) do
  local key = string.format("%.2f", r.point.c)
  if not by_c[key] then by_c[key] = {}; order[#order + 1] = key end
  table.insert(by_c[key], r)
end
for _, key in ipairs(order) do curves[#curves + 1] = {title = "c = " .. key, results = by_c[key]} end
bilayer.write_text(o.figures .. "/mass_ratio.md", bilayer.layers_table(results, "c, M/m",
  function(p) return string.format("%.2f, %.4g", p.c, p.mass_ratio) end))
bilayer.sweep_figures(o.figures .. "/mass_ratio", "mass ratio M/m (light / heavy)", curves,
                      function(p) return p.mass_ratio end,
                      "set logscale x\nset arrow 1 from 0.2476, graph 0 to 0.2476, graph 1 nohead dt 3\n" ..
                      "set label 1 'experiment' at 0.2476, graph 0.95 offset 0.5,0")
