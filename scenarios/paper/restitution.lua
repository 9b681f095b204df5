-- paper/restitution.lua: claims 1 and 6 (the paper's Fig. 2): the light layer's velocity
-- distribution and F for e_n = 0.4 ... 0.8. e= sets the restitution of the four collision types
-- other than heavy-heavy (which stays 0.5, as in the baseline), so e = 0.7 is the baseline.
--   bilayer scenario paper/restitution.lua [values=0.4,0.5,0.6,0.7,0.8] [time=8] [transient=2]
--     [jobs=2] [dir=results/paper] [figures=docs/reproduction]
local results, o = bilayer.paper_sweep{
  name = "restitution", values = "0.4,0.5,0.6,0.7,0.8",
  point = function(v) return {e = v} end,
  stem = function(p) return string.format("e%.2f", p.e) end,
  column = "e_n", cell = function(p) return string.format("%.2f", p.e) end,
  xlabel = "restitution e_n (hl, ll, hp, lp; hh = 0.5)", title = "c = 0.2, Gamma = 2, f = 50 Hz",
  x = function(p) return p.e end,
}

-- Fig. 2: P(vx/v0) of the light layer on a log scale against the unit Gaussian
local curves = {}
for _, r in ipairs(results) do
  if r.summary then
    curves[#curves + 1] = {layer = r.summary.light, title = string.format("e_n = %.1f (F = %.3f)",
                           r.point.e, r.summary.light.F_h)}
  end
end
bilayer.distributions_figure(o.figures .. "/fig2_distributions.png", curves)
