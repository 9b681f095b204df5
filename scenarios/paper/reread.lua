-- paper/reread.lua: claims 9 and 10 read again, on the same runs of the baseline at mu = 0.5
-- and mu = 0. Claim 10: the light layer's velocity correlations as the report measured them
-- (instantaneous velocities, 0.75 mm bins, C_par and C_perp in units of <vx^2>) and as a
-- particle-tracking experiment would (displacements over a 1/60 s camera frame, one-diameter
-- bins, C = <v_i . v_j> in units of <v^2>). Claim 9: the tail slopes of P_ll(z) and P_lh(z)
-- fitted with k = 0 over several ranges, against the prediction for in-plane normals (the
-- observer's beta) and against a Monte Carlo prediction that draws the contact normals' tilt
-- from the measured ones and the velocities from both layers' measured spreads.
-- Writes FIGURES/correlation.md, FIGURES/correlation.png and FIGURES/first_collision_fits.md.
-- report=true rebuilds them from the summaries of an earlier run.
--   bilayer scenario paper/reread.lua [mus=0.5,0] [time=3.5] [transient=0.5] [seed=1]
--     [draws=2e6] [jobs=2] [dir=results/paper] [figures=docs/reproduction] [report=false]
local dir = param("dir", "results/paper")
local figures = param("figures", "docs/reproduction")
local jobs = param("jobs", 2)
local mus = bilayer.numbers(param("mus", "0.5,0"))
local time = param("time", 3.5)
local transient = param("transient", 0.5)
local seed = param("seed", 1)
local report = param("report", false)
local draws = param("draws", 2000000) -- of the Monte Carlo prediction
local point = param("point", false) -- set by the sweep: run one point
local summary = param("summary", "none")
local d = 2 * bilayer.paper.radius

if point then
  local sim, heavy, light = bilayer.baseline{mu = param("mu", 0.5), seed = seed}
  bilayer.default_output(sim, "reread", 1)
  local inst = sim:observe("correlation", {species = light, start = transient, interval = 0.0113})
  -- frames 1/60 s long, one every 0.0339 s (incommensurate with the plate's 0.02 s)
  local camera = sim:observe("correlation", {species = light, start = transient, interval = 0.0339,
                                             frame = 1 / 60, rmax = 10 * d, bins = 10})
  local camera_inst = sim:observe("correlation", {species = light, start = transient,
                                                  interval = 0.0113, rmax = 10 * d, bins = 10})
  local fc = sim:observe("first_collision", {species = light, partner = heavy, start = transient})
  sim:run{time = time}
  local r = fc:result()
  local out = {first_collision = {}}
  for _, k in ipairs{"same_h", "other_h", "nz_same", "nz_other", "s1sq", "s2sq", "s1zsq", "s2zsq",
                     "beta_same", "beta_other", "slope_same_h", "slope_same_h_err",
                     "slope_other_h", "slope_other_h_err"} do
    out.first_collision[k] = r[k]
  end
  for name, o in pairs{inst = inst, camera = camera, camera_inst = camera_inst} do
    local r = o:result()
    out[name] = {r = r.r, C = r.C, C_err = r.C_err, C_par = r.C_par, C_par_err = r.C_par_err,
                 C_perp = r.C_perp, C_perp_err = r.C_perp_err, pairs = r.pairs, v2 = r.v2}
  end
  bilayer.summary(out) -- for bilayer.sweep (the file BILAYER_SUMMARY names)
  if summary ~= "none" then bilayer.save_table(summary, out) end
  return
end

bilayer.mkdir(figures)
local points = {}
for _, mu in ipairs(mus) do
  points[#points + 1] = {point = true, mu = mu, seed = seed, time = time, transient = transient}
end
local function stem(p) return string.format("mu%g_seed%d", p.mu, p.seed) end
local sub = dir .. "/reread"
local results
if report then
  results = bilayer._saved_summaries(sub, points, stem)
else
  results = bilayer.sweep{scenario = "paper/reread.lua", dir = sub, points = points,
                          jobs = jobs, stem = stem}
end

local lines = {"| mu | velocities | bin (mm) | C_par / <vx^2> | C_perp / <vx^2> | C = <v_i . v_j> / <v^2> | pairs |",
               "| --- | --- | --- | --- | --- | --- | --- |"}
local script = {"set terminal pngcairo size 900,650 noenhanced", "set grid", "set key top right",
                "set output '" .. figures .. "/correlation.png'",
                "set xlabel 'r / d (d = 3 mm)'", "set ylabel 'C(r) = <v_i . v_j> / <v^2>'",
                "set xrange [0:10]", "set yrange [-0.05:*]"}
local plots = {}
for k, res in ipairs(results) do
  local s, mu = res.summary, res.point.mu
  if s then
    for _, which in ipairs{{"camera", "1/60 s frames"}, {"camera_inst", "instantaneous"}} do
      local c = s[which[1]]
      for b = 1, math.min(3, #c.r) do
        lines[#lines + 1] = string.format("| %g | %s | %.0f-%.0f | %.4f +- %.4f | %.4f +- %.4f | %.4f +- %.4f | %d |",
          mu, which[2], 1e3 * (c.r[b] - d / 2), 1e3 * (c.r[b] + d / 2), c.C_par[b], c.C_par_err[b],
          c.C_perp[b], c.C_perp_err[b], c.C[b], c.C_err[b], c.pairs[b])
      end
      local rows = {}
      for b = 1, #c.r do rows[b] = {c.r[b] / d, c.C[b], c.C_err[b]} end
      script[#script + 1] = bilayer.gnuplot_data("C" .. k .. which[1], rows)
      plots[#plots + 1] = string.format("$C%d%s u 1:2:3 w yerrorlines t 'mu = %g, %s, d bins'", k,
                                        which[1], mu, which[2])
    end
    local c = s.inst
    local rows = {}
    for b = 1, #c.r do
      if c.pairs[b] >= 100 then rows[#rows + 1] = {c.r[b] / d, c.C[b], c.C_err[b]} end
    end
    script[#script + 1] = bilayer.gnuplot_data("I" .. k, rows)
    plots[#plots + 1] = string.format("$I%d u 1:2:3 w yerrorbars pt 7 ps 0.5 t 'mu = %g, instantaneous, d/4 bins'", k, mu)
    for b = 1, #c.r do
      if c.r[b] > d then -- the report's reading: the first bin beyond contact (r > d)
        local w = c.r[2] - c.r[1]
        lines[#lines + 1] = string.format("| %g | instantaneous (the report's bins) | %.2f-%.2f | %.4f +- %.4f | %.4f +- %.4f | %.4f +- %.4f | %d |",
          mu, 1e3 * (c.r[b] - w / 2), 1e3 * (c.r[b] + w / 2), c.C_par[b], c.C_par_err[b],
          c.C_perp[b], c.C_perp_err[b], c.C[b], c.C_err[b], c.pairs[b])
        break
      end
    end
  else
    lines[#lines + 1] = string.format("| %g | failed (%s) | | | | | |", mu, tostring(res.status))
  end
end

-- claim 9: weighted least squares of ln(count) = c + slope z over the bins of width 0.25 in
-- lo < z < hi with 20 counts or more (the observer's rule), z in units of s1^2; the events
-- may carry weights (a Monte Carlo's kernel), the fit's weight is then the bin's count
local function fit_tail(zs, unit, lo, hi, weights)
  local width, sum, cnt = 0.25, {}, {}
  for i = 1, #zs do
    local z = zs[i] / unit
    if z > lo and z < hi then
      local b = math.floor((z - lo) / width)
      sum[b] = (sum[b] or 0) + (weights and weights[i] or 1)
      cnt[b] = (cnt[b] or 0) + 1
    end
  end
  local S, Sx, Sy, Sxx, Sxy, rows = 0, 0, 0, 0, 0, {}
  for b, c in pairs(cnt) do
    local x = lo + (b + 0.5) * width
    if c >= 20 and x < hi then
      local y = math.log(sum[b])
      rows[#rows + 1] = {x, y, c}
      S, Sx, Sy, Sxx, Sxy = S + c, Sx + c * x, Sy + c * y, Sxx + c * x * x, Sxy + c * x * y
    end
  end
  if #rows < 4 then return 0 / 0, 0 / 0 end
  local D = S * Sxx - Sx * Sx
  local slope, c0 = (S * Sxy - Sx * Sy) / D, (Sxx * Sy - Sx * Sxy) / D
  local chi2 = 0
  for _, r in ipairs(rows) do chi2 = chi2 + r[3] * (r[2] - c0 - slope * r[1])^2 end
  return slope, math.sqrt(S / D * chi2 / (#rows - 2))
end

-- the prediction for the measured geometry: light velocities Gaussian with the light layer's
-- horizontal and vertical spreads, the partner's with its own, the contact normal's tilt
-- |n_z| drawn from the measured collisions (pointing down from a light sphere to a heavy one,
-- either way between two light ones), its azimuth uniform, each draw weighted by the
-- hard-sphere kernel (g . n) Theta(g . n); z_h = v1h . v1h* after a smooth collision
local function predicted(fc, other, draws, rng_seed)
  local P = bilayer.paper
  local m1 = P.light_mass
  local m2 = other and P.heavy_mass or P.light_mass
  local q, e = m2 / (m1 + m2), P.e_n
  local s1, s1z = math.sqrt(fc.s1sq), math.sqrt(fc.s1zsq)
  local s2 = math.sqrt(other and fc.s2sq or fc.s1sq)
  local s2z = math.sqrt(other and fc.s2zsq or fc.s1zsq)
  local nzs = other and fc.nz_other or fc.nz_same
  math.randomseed(rng_seed)
  local function gauss()
    return math.sqrt(-2 * math.log(1 - math.random())) * math.cos(2 * math.pi * math.random())
  end
  local zs, ws = {}, {}
  for _ = 1, draws do
    local nz = nzs[math.random(#nzs)]
    if other or math.random() < 0.5 then nz = -nz end
    local phi, nh = 2 * math.pi * math.random(), math.sqrt(math.max(0, 1 - nz * nz))
    local nx, ny = nh * math.cos(phi), nh * math.sin(phi)
    local v1x, v1y, v1z = s1 * gauss(), s1 * gauss(), s1z * gauss()
    local gn = (v1x - s2 * gauss()) * nx + (v1y - s2 * gauss()) * ny + (v1z - s2z * gauss()) * nz
    if gn > 0 then
      local k = q * (1 + e) * gn
      zs[#zs + 1] = v1x * (v1x - k * nx) + v1y * (v1y - k * ny)
      ws[#ws + 1] = gn
    end
  end
  return zs, ws
end

local F = bilayer.fmt_value
local ranges = {{-4, -0.5}, {-3, -0.5}, {-5, -0.5}, {-6, -0.5}, {-4, -1}, {-2, -0.25}}
local fl = {"Slopes of ln P(z) for z < 0 (horizontal z = v . v* in units of <vx^2> of the light " ..
            "layer), fitted with k = 0 (ln P = c + slope z, 0.25-wide bins with 20 counts or more) " ..
            "over each range. Predictions: the observer's beta (Gaussian velocities, normals in the " ..
            "plane) and the Monte Carlo of the measured geometry (normal tilts drawn from the " ..
            "measured collisions, both layers' measured horizontal and vertical spreads; " ..
            string.format("%.0e", draws) .. " draws, fitted over -4 < z < -0.5 like the data).", "",
            "| mu | pair | collisions | median abs(n_z) | -4..-0.5 | -3..-0.5 | -5..-0.5 | -6..-0.5 | -4..-1 | -2..-0.25 | " ..
            "beta (normals in the plane) | Monte Carlo, measured normals |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"}
for _, res in ipairs(results) do
  local fc = res.summary and res.summary.first_collision
  if fc then
    for _, pair in ipairs{{"ll", fc.same_h, false, fc.beta_same, fc.nz_same},
                          {"lh", fc.other_h, true, fc.beta_other, fc.nz_other}} do
      local cells = {}
      for k, r in ipairs(ranges) do cells[k] = F(fit_tail(pair[2], fc.s1sq, r[1], r[2])) end
      local zs, ws = predicted(fc, pair[3], draws, 7)
      local nz = {}
      for i = 1, #pair[5] do nz[i] = pair[5][i] end
      table.sort(nz)
      fl[#fl + 1] = string.format("| %g | %s | %d | %.2f | %s | %.3f | %s |", res.point.mu, pair[1],
                                  #pair[2], nz[#nz // 2 + 1] or 0 / 0, table.concat(cells, " | "),
                                  pair[4], F(fit_tail(zs, fc.s1sq, -4, -0.5, ws)))
    end
  end
end
bilayer.write_text(figures .. "/first_collision_fits.md", table.concat(fl, "\n") .. "\n")
bilayer.write_text(figures .. "/correlation.md", table.concat(lines, "\n") .. "\n")
script[#script + 1] = "plot " .. table.concat(plots, ", ") .. ", 0 w l lc rgb 'black' notitle"
if #plots > 0 then bilayer.gnuplot(table.concat(script, "\n") .. "\n") end
print("wrote " .. figures .. "/correlation.png")
