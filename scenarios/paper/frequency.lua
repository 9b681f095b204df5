-- paper/frequency.lua: claim 5: F and T_g of the light layer against the drive frequency,
-- f = 50 ... 90 Hz at Gamma = 2 (the amplitude falls as 1/f^2).
--   bilayer scenario paper/frequency.lua [values=50,60,70,80,90] [c=0.2] [time=8]
--     [transient=2] [jobs=2] [dir=results/paper] [figures=docs/reproduction]
local o = bilayer.paper_options()
local values = param("values", "50,60,70,80,90")
local c = param("c", 0.2)
local points = {}
for _, v in ipairs(bilayer.numbers(values)) do points[#points + 1] = {f = v, c = c} end
local results = bilayer.paper_points(o, "frequency", points,
                                     function(p) return string.format("f%g", p.f) end)
bilayer.write_text(o.figures .. "/frequency.md", bilayer.layers_table(results, "f (Hz)",
  function(p) return string.format("%g", p.f) end))
bilayer.sweep_figures(o.figures .. "/frequency", "plate frequency f (Hz), Gamma = 2",
                      {{title = string.format("c = %g", c), results = results}},
                      function(p) return p.f end)
