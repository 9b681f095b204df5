-- paper/restitution.lua: claims 1 and 6 (the paper's Fig. 2): the light layer's velocity
-- distribution and F for e_n = 0.4 ... 0.8. e= sets the restitution of the four collision types
-- other than heavy-heavy (which stays 0.5, as in the baseline), so e = 0.7 is the baseline.
--   bilayer scenario paper/restitution.lua [values=0.4,0.5,0.6,0.7,0.8] [time=8] [transient=2]
--     [jobs=2] [dir=results/paper] [figures=docs/reproduction]
local o = bilayer.paper_options()
local values = param("values", "0.4,0.5,0.6,0.7,0.8")
local points = {}
for v in tostring(values):gmatch("[^,]+") do points[#points + 1] = {e = tonumber(v)} end
local results = bilayer.paper_points(o, "restitution", points,
                                     function(p) return string.format("e%.2f", p.e) end)
bilayer.write_text(o.figures .. "/restitution.md", bilayer.layers_table(results, "e_n",
  function(p) return string.format("%.2f", p.e) end))
bilayer.sweep_figures(o.figures .. "/restitution", "restitution e_n (hl, ll, hp, lp; hh = 0.5)",
                      {{title = "c = 0.2, Gamma = 2, f = 50 Hz", results = results}},
                      function(p) return p.e end)

-- Fig. 2: P(vx/v0) of the light layer on a log scale against the unit Gaussian
local script = {"set terminal pngcairo size 900,650 noenhanced", "set grid", "set logscale y",
                "set xlabel 'v / v0 (vx, vy pooled; v0 = sqrt(<vx^2>))'",
                "set ylabel 'P(v / v0)'", "set xrange [-5:5]", "set yrange [1e-5:1]",
                "set output '" .. o.figures .. "/fig2_distributions.png'"}
local plots = {}
for k, r in ipairs(results) do
  local s = r.summary
  if s then
    local rows = {}
    for i = 1, #s.light.x_h do
      if s.light.p_h[i] > 0 then rows[#rows + 1] = {s.light.x_h[i], s.light.p_h[i]} end
    end
    script[#script + 1] = bilayer.gnuplot_data("P" .. k, rows)
    plots[#plots + 1] = string.format("$P%d u 1:2 w l lw 2 t 'e_n = %.1f (F = %.3f)'", k, r.point.e,
                                      s.light.F_h)
  end
end
plots[#plots + 1] = "exp(-x*x/2)/sqrt(2*pi) w l dt 2 lc rgb 'magenta' t 'Gaussian'"
script[#script + 1] = "plot " .. table.concat(plots, ", ")
bilayer.gnuplot(table.concat(script, "\n") .. "\n")
print("wrote " .. o.figures .. "/fig2_distributions.png")
