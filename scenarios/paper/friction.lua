-- paper/friction.lua: the friction sweep of docs/model.md (the paper does not give mu):
-- F and T_g of the light layer for mu = 0, 0.25, 0.5, 1 (every pair type, the plate included).
--   bilayer scenario paper/friction.lua [values=0,0.25,0.5,1] [time=8] [transient=2] [jobs=2]
--     [dir=results/paper] [figures=docs/reproduction]
local o = bilayer.paper_options()
local values = param("values", "0,0.25,0.5,1")
local points = {}
for _, v in ipairs(bilayer.numbers(values)) do points[#points + 1] = {mu = v} end
local results = bilayer.paper_points(o, "friction", points,
                                     function(p) return string.format("mu%.2f", p.mu) end)
bilayer.write_text(o.figures .. "/friction.md", bilayer.layers_table(results, "mu",
  function(p) return string.format("%.2f", p.mu) end))
bilayer.sweep_figures(o.figures .. "/friction", "friction coefficient mu (every pair type)",
                      {{title = "c = 0.2, Gamma = 2, f = 50 Hz", results = results}},
                      function(p) return p.mu end)
