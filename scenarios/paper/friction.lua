-- paper/friction.lua: the friction sweep of docs/model.md (the paper does not give mu):
-- F and T_g of the light layer for mu = 0, 0.25, 0.5, 1 (every pair type, the plate included).
--   bilayer scenario paper/friction.lua [values=0,0.25,0.5,1] [time=8] [transient=2] [jobs=2]
--     [dir=results/paper] [figures=docs/reproduction]
bilayer.paper_sweep{
  name = "friction", values = "0,0.25,0.5,1",
  point = function(v) return {mu = v} end,
  stem = function(p) return string.format("mu%.2f", p.mu) end,
  column = "mu", cell = function(p) return string.format("%.2f", p.mu) end,
  xlabel = "friction coefficient mu (every pair type)", title = "c = 0.2, Gamma = 2, f = 50 Hz",
  x = function(p) return p.mu end,
}
