-- paper/frequency.lua: claim 5: F and T_g of the light layer against the drive frequency,
-- f = 50 ... 90 Hz at Gamma = 2 (the amplitude falls as 1/f^2).
--   bilayer scenario paper/frequency.lua [values=50,60,70,80,90] [coverage=0.2] [time=8]
--     [transient=2] [jobs=2] [dir=results/paper] [figures=docs/reproduction]
local c = param("coverage", 0.2)
bilayer.paper_sweep{
  name = "frequency", values = "50,60,70,80,90",
  point = function(v) return {f = v, c = c} end,
  stem = function(p) return string.format("f%g", p.f) end,
  column = "f (Hz)", cell = function(p) return string.format("%g", p.f) end,
  xlabel = "plate frequency f (Hz), Gamma = 2", title = string.format("c = %g", c),
  x = function(p) return p.f end,
}
