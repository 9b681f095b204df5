-- SPDX-License-Identifier: GPL-3.0-or-later
-- chung_ooi_oblique.lua: the oblique impacts of Chung & Ooi's tests 4 to 8, for both laws. Each
-- point of a sweep runs in the simulator at dt = t_c / 100 and t_c / 200 and is compared with
-- the law's reference integration (the pass criterion) and with Walton's rigid-body curves
-- (printed; exact only where the reference slides throughout and F_n never pulls).
-- spec: {number=, cases={{name=, b1=, b2=}}, e=, mu=, points={{x=, vn=, vt=, w1=, w2=}},
-- quantities={{name=, of=function(r, pt) return y end}}, xlabel=}. Returns nothing; finishes.
local C = require "bilayer.test"
local CO = require "chung_ooi"

return function(spec)
  local worst, worst_walton, orders = 0, 0, {}
  for _, case in ipairs(spec.cases) do
    local p = CO.pair(case.b1, case.b2)
    for _, kind in ipairs{"hertz", "linear"} do
      local label = string.format("test %d, %s, %s", spec.number, case.name, kind)
      local rows, cols = {}, {}
      for _, pt in ipairs(spec.points) do
        local _, tc = CO.hertz_analytic(p, pt.vn)
        local law, f = CO.law(kind, p, {e = spec.e, mu = spec.mu, tn = tc})
        local o = {vn = pt.vn, vt = pt.vt, w1 = pt.w1, w2 = pt.w2, t_est = tc, mu = spec.mu}
        local ref = CO.reference(p, f, o)
        o.per = 100
        local s1 = CO.impact(p, law, o)
        o.per = 200
        local s2 = CO.impact(p, law, o)
        local wal = CO.walton(p, o, s1.e)
        -- Walton's curve is the law's own where it slides throughout (J_t = mu J_n if F_n never
        -- pulls; a dashpot's pull at the end adds mu times its impulse)
        local slides = ref.slides and wal.sliding
        local row = {pt.x}
        for q, quantity in ipairs(spec.quantities) do
          local y1, y2, yr, yw = quantity.of(s1, pt), quantity.of(s2, pt), quantity.of(ref, pt), quantity.of(wal, pt)
          cols[q] = cols[q] or {}
          cols[q][#cols[q] + 1] = {y1, yr, y2, yw, slides}
          for _, y in ipairs{y1, yr, y2, yw} do row[#row + 1] = y end
        end
        rows[#rows + 1] = row
      end
      for q, quantity in ipairs(spec.quantities) do
        local scale = 0
        for _, c in ipairs(cols[q]) do scale = math.max(scale, math.abs(c[2])) end
        local d1, d2, dw = 0, 0, 0
        for _, c in ipairs(cols[q]) do
          d1, d2 = math.max(d1, math.abs(c[1] - c[2]) / scale), math.max(d2, math.abs(c[3] - c[2]) / scale)
          if c[5] then dw = math.max(dw, math.abs(c[1] - c[4]) / scale) end
        end
        local order = math.log(d1 / d2, 2)
        orders[#orders + 1] = order
        -- the tangential spring is first order (the release edge and the Coulomb cap's kinks
        -- are not corrected): such an event costs up to one step of the tangential
        -- oscillation's phase, pi dt / t_c = 3.1e-2 of the curve's scale at t_c / 100. The
        -- normal impacts meet (pi dt / t_c)^2; the orders printed show which part limits
        local tol = math.pi / 100
        C.check(d1 <= tol, "%s: %s, largest deviation from the law's solution %.2e of the curve's scale %.4g " ..
                "at t_c/100 (tolerance %.1e), %.2e at t_c/200: order %.2f", label, quantity.name, d1, scale, tol, d2, order)
        print(string.format("    %s against Walton's rigid-body curve where the law slides throughout: %.2e",
                            quantity.name, dw))
        worst, worst_walton = math.max(worst, d1), math.max(worst_walton, dw)
      end
      local header = {spec.xlabel}
      for _, quantity in ipairs(spec.quantities) do
        header[#header + 1] = quantity.name .. ": bilayer t_c/100, the law's, bilayer t_c/200, Walton"
      end
      CO.save(string.format("co%d_%s_%s", spec.number, case.name, kind), table.concat(header, "; "), rows)
    end
  end
  local lo, hi = math.huge, -math.huge
  for _, x in ipairs(orders) do lo, hi = math.min(lo, x), math.max(hi, x) end
  print(string.format("test %d: worst deviation %.2e of the curve's scale at t_c/100 (orders %.2f to %.2f); " ..
                      "%.2e from Walton's curves where sliding", spec.number, worst, lo, hi, worst_walton))
  C.finish()
end
