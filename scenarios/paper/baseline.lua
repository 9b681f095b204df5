-- paper/baseline.lua: claims 1, 8, 9 and 10 on the baseline (Gamma = 2, f = 50 Hz, c = 0.2),
-- two independent seeds side by side, every observer attached: F of both layers (horizontal and
-- vertical), the transient, collision statistics (lh collisions between two ll), a trajectory
-- (Fig. 5), first-collision distributions P_lh(z), P_ll(z) (Fig. 6), velocity correlations,
-- and the experiment's camera-frame velocities (1/60 s frames) against instantaneous ones.
--   bilayer scenario paper/baseline.lua [time=8] [transient=2] [seeds=1,2] [jobs=2]
--     [dir=results/paper] [figures=docs/reproduction]
local o = bilayer.paper_options()
local seeds = param("seeds", "1,2")
local points = {}
for _, v in ipairs(bilayer.numbers(seeds)) do points[#points + 1] = {full = true, seed = v} end
local results = bilayer.paper_points(o, "baseline", points,
                                     function(p) return string.format("seed%d", p.seed) end)
local F = bilayer.fmt_value
local out = {"## Layers (claim 1)", "", bilayer.layers_table(results, "seed",
             function(p) return tostring(p.seed) end), "## Camera frames (1/60 s) against instantaneous velocities", "",
             "| seed | layer | F instantaneous | F camera | T_g instantaneous (J) | T_g camera (J) |",
             "| --- | --- | --- | --- | --- | --- |"}
for _, r in ipairs(results) do
  local s = r.summary
  if s then
    for _, layer in ipairs{{"light", s.light, s.camera}, {"heavy", s.heavy, s.camera_heavy}} do
      local a, b = layer[2], layer[3]
      out[#out + 1] = string.format("| %d | %s | %s | %s | %.4g | %.4g |", r.point.seed, layer[1],
                                    F(a.F_h, a.F_h_err), F(b.F_h, b.F_h_err), a.temperature_mean,
                                    b.temperature_mean)
    end
  end
end
out[#out + 1] = ""
out[#out + 1] = "## Collisions of light particles (claim 8), first collisions (claim 9), correlations (claim 10)"
out[#out + 1] = ""
out[#out + 1] = "| seed | rate lh (1/s) | rate ll | rate plate | lh between two ll (mean) | " ..
                "slope P_ll(z<0) fit / predicted | slope P_lh(z<0) fit | largest abs C_par / error (r > 2d) | largest abs C_perp / error (r > 2d) | bins |"
out[#out + 1] = "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for _, r in ipairs(results) do
  local s = r.summary
  if s then
    local c, fc, co = s.collisions, s.first_collision, s.correlation
    -- rate by partner species: heavy, light, plate (species order, plate last)
    -- molecular chaos: beyond two diameters every C(r) bin should be zero within its error
    local worst, bins = {0, 0}, 0
    for i = 1, #co.r do
      if co.r[i] > 4 * bilayer.paper.radius and co.pairs[i] > 0 then
        bins = bins + 1
        for k, key in ipairs{"C_par", "C_perp"} do
          local z = math.abs(co[key][i]) / co[key .. "_err"][i]
          if z > worst[k] then worst[k] = z end
        end
      end
    end
    -- (the observer's beta_other assumes contact normals spread evenly in the plane, which the
    -- tilted light-heavy normals are not: the P_lh prediction from the measured normals is
    -- paper/reread.lua's, first_collision_fits.md)
    out[#out + 1] = string.format("| %d | %.1f | %.1f | %.1f | %.2f | %s / %.3f | %s | %.2f | %.2f | %d |",
      r.point.seed, c.rate[1], c.rate[2], c.rate[3], c.between_mean,
      F(fc.slope_same_h, fc.slope_same_h_err), fc.beta_same, F(fc.slope_other_h, fc.slope_other_h_err),
      worst[1], worst[2], bins)
  end
end
bilayer.write_text(o.figures .. "/baseline.md", table.concat(out, "\n") .. "\n")

-- the standard figures of the first seed (Fig. 1 top view, Fig. 5, Fig. 6, C(r), distributions)
local first = results[1]
if first.summary then
  local pid = bilayer.spawn({"plot", first.file, o.figures .. "/baseline"},
                            {log = o.dir .. "/baseline/plot.log"})
  local _, status = bilayer.wait()
  print(string.format("bilayer plot %s: status %d (figures %s/baseline_*.png)", first.file, status,
                      o.figures))
  assert(pid)
  -- both layers, horizontal and vertical, against the Gaussian (log scale), and the transient
  local s = first.summary
  local script = {"set terminal pngcairo size 900,650 noenhanced", "set grid", "set logscale y",
                  "set xlabel 'v / v0'", "set ylabel 'P(v / v0)'", "set xrange [-6:6]",
                  "set yrange [1e-5:2]", "set output '" .. o.figures .. "/layers_distributions.png'"}
  local plots = {}
  for k, c in ipairs{{"light", "h", "light vx, vy"}, {"light", "z", "light vz"},
                     {"heavy", "h", "heavy vx, vy"}, {"heavy", "z", "heavy vz"}} do
    local layer, rows = s[c[1]], {}
    for i = 1, #layer["x_" .. c[2]] do
      if layer["p_" .. c[2]][i] > 0 then rows[#rows + 1] = {layer["x_" .. c[2]][i], layer["p_" .. c[2]][i]} end
    end
    script[#script + 1] = bilayer.gnuplot_data("L" .. k, rows)
    plots[#plots + 1] = string.format("$L%d u 1:2 w l lw 2 t '%s: F = %.2f'", k, c[3],
                                      c[2] == "h" and layer.F_h or layer.F_z)
  end
  plots[#plots + 1] = "exp(-x*x/2)/sqrt(2*pi) w l dt 2 lc rgb 'black' t 'Gaussian'"
  script[#script + 1] = "plot " .. table.concat(plots, ", ")
  script[#script + 1] = "unset logscale y\nset autoscale\nset output '" .. o.figures ..
                        "/transient.png'\nset format y '%.2g'\nset xlabel 't (s)'\nset ylabel 'T_g of the light layer (J)'"
  local rows = {}
  local z = s.light_from_zero
  for i = 1, #z.time do rows[i] = {z.time[i], z.temperature[i]} end
  script[#script + 1] = bilayer.gnuplot_data("T", rows)
  script[#script + 1] = string.format("set arrow 1 from %g, graph 0 to %g, graph 1 nohead dt 3\n" ..
                                      "plot $T u 1:2 w l t 'T_g (sampled every 0.01 s)'",
                                      o.transient, o.transient)
  bilayer.gnuplot(table.concat(script, "\n") .. "\n")
  print("wrote " .. o.figures .. "/layers_distributions.png, " .. o.figures .. "/transient.png")
end
