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
local curves = {}
for _, r in ipairs(results) do
  local s = r.summary
  if s and not r.point.mu and (not r.point.seed or r.point.seed == o.seed) then
    curves[#curves + 1] = {layer = s.light, title = string.format("heavy %s: F = %.3f +- %.3f",
                           r.point.glued and "glued" or "free", s.light.F_h, s.light.F_h_err)}
  end
end
bilayer.distributions_figure(o.figures .. "/glued_distributions.png", curves)
