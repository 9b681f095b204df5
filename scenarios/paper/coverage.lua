-- paper/coverage.lua: claim 2 (the paper's Fig. 3): the light layer's F against the coverage c,
-- c = 0.1 ... 0.8 at Gamma = 2, f = 50 Hz, and T_g against c (claim 5's "T_g decreases with c").
--   bilayer scenario paper/coverage.lua [time=8] [transient=2] [jobs=2] [dir=results/paper]
--     [figures=docs/reproduction] [values=0.1,0.2,...]
bilayer.paper_sweep{
  name = "coverage", values = "0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8",
  point = function(v) return {c = v} end,
  stem = function(p) return string.format("c%.2f", p.c) end,
  column = "c", cell = function(p) return string.format("%.2f", p.c) end,
  xlabel = "coverage c of the light layer", title = "bilayer, Gamma = 2, f = 50 Hz",
  x = function(p) return p.c end,
  extra = "set object 1 rect from graph 0, first 2.95 to graph 1, first 3.05 " ..
          "fc rgb '#dddddd' fs solid 0.5 behind\n" ..
          "set label 1 'experiment: |F - 3| <= 0.05' at graph 0.45, first 3.025",
}
