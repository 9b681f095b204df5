-- SPDX-License-Identifier: GPL-3.0-or-later
-- chung_ooi_normal.lua: Chung & Ooi's tests 1 and 2, an elastic normal impact (two spheres, or a
-- sphere on the rigid plane), for both laws: the force against time, the contact time and the
-- largest overlap against Hertz's solution (hertz) or the harmonic oscillator (linear), and the
-- whole force curve against the law's reference integration. Returns run(number, cases).
local C = require "bilayer.test"
local CO = require "chung_ooi"

return function(number, cases, v)
  local worst = 0
  for _, case in ipairs(cases) do
    local p = CO.pair(case[1], case[2])
    local dmax, tc, fmax = CO.hertz_analytic(p, v)
    for _, kind in ipairs{"hertz", "linear"} do
      local law, f = CO.law(kind, p, {e = 1, tn = tc})
      if kind == "linear" then -- the harmonic oscillator: a half period of pi / omega
        dmax, fmax = v * tc / math.pi, f.elastic(v * tc / math.pi)
      end
      local ref = CO.reference(p, f, {vn = v, t_est = tc})
      local sim = CO.impact(p, law, {vn = v, t_est = tc, per = 100, trace = true})
      local label = string.format("test %d, %s, %s", number, case.name, kind)
      print(string.format("%s: t_c %.5e s (analytic %.5e), delta_max %.5e m (%.5e), F_max %.5e N (%.5e)",
                          label, sim.tc, tc, sim.xi_max, dmax, f.elastic(sim.xi_max), fmax))
      -- the reference integration reproduces the analytic numbers (it is the check's yardstick)
      C.close(ref.tc, tc, 1e-5, label .. ": reference contact time against the analytic one")
      C.close(ref.xi_max, dmax, 1e-5, label .. ": reference largest overlap against the analytic one")
      -- dt = t_c / 100, a second-order integrator: (pi dt / t_c)^2 = 9.9e-4 bounds each error
      local tol = (math.pi / 100) ^ 2
      local d = {math.abs(sim.tc / tc - 1), math.abs(sim.xi_max / dmax - 1),
                 math.abs(f.elastic(sim.xi_max) / fmax - 1), math.abs(sim.e - 1)}
      C.close(sim.tc, tc, tol, label .. ": contact time")
      C.close(sim.xi_max, dmax, tol, label .. ": largest overlap")
      C.close(f.elastic(sim.xi_max), fmax, tol, label .. ": largest force")
      C.close(sim.e, 1, tol, label .. ": elastic, the speed is restored")
      -- the force curve, F(xi(t)) at each step against the reference at the same time
      local rows, k = {}, 1
      for _, row in ipairs(sim.trace) do
        local t = row[1]
        while k < #ref.trace - 1 and ref.trace[k + 1][1] < t do k = k + 1 end
        local a, b = ref.trace[k], ref.trace[k + 1] or ref.trace[k]
        local fr = b[1] > a[1] and a[2] + (b[2] - a[2]) * (t - a[1]) / (b[1] - a[1]) or a[2]
        rows[#rows + 1] = {f.elastic(row[2]), fr, t}
      end
      local dev = CO.worst(rows, fmax)
      C.check(dev <= tol, "%s: force curve, largest deviation %.2e of F_max (tolerance %.1e)", label, dev, tol)
      for _, x in ipairs(d) do dev = math.max(dev, x) end
      worst = math.max(worst, dev)
      local out, refrows = {}, {}
      for _, r in ipairs(rows) do out[#out + 1] = {r[3], r[1]} end
      for _, r in ipairs(ref.trace) do refrows[#refrows + 1] = {r[1], r[2]} end
      CO.save(string.format("co%d_%s_%s", number, case.name, kind), "t (s) F (N), bilayer", out)
      CO.save(string.format("co%d_%s_%s_ref", number, case.name, kind), "t (s) F (N), reference", refrows)
    end
  end
  print(string.format("test %d: worst deviation %.2e", number, worst))
  C.finish()
end
