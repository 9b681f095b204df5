-- paper/finite_size.lua: beyond the paper: the finite-size effect on F: the baseline box
-- (50 x 50 heavy), 100 x 100 and 158 x 158 (10 x the particles), same coverage.
--   bilayer scenario paper/finite_size.lua [sizes=50,100,158] [time=4] [transient=2] [jobs=2]
--     [dir=results/paper] [figures=docs/reproduction]
local o = bilayer.paper_options{time = 4}
local sizes = param("sizes", "50,100,158")
local points = {}
for _, v in ipairs(bilayer.numbers(sizes)) do points[#points + 1] = {nx = v, ny = v} end
local results = bilayer.paper_points(o, "finite_size", points,
                                     function(p) return string.format("n%d", p.nx) end)
bilayer.write_text(o.figures .. "/finite_size.md", bilayer.layers_table(results, "heavy lattice (particles)",
  function(p) return string.format("%d x %d (%d)", p.nx, p.ny,
                                   math.floor(p.nx * p.ny * (1 + 0.2 * 2519.17 / 2500) + 0.5)) end))
bilayer.sweep_figures(o.figures .. "/finite_size", "heavy particles in the box",
                      {{title = "c = 0.2, Gamma = 2, f = 50 Hz", results = results}},
                      function(p) return p.nx * p.ny end, "set logscale x")
