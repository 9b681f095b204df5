-- Head-on binary collisions of the five baseline types: restitution e_n within 1e-4 and
-- duration t_n within 1e-3 relative at dt = t_n/100, converging at second order in dt; the
-- clamped variant too. (The order is measured from t_n/100 to t_n/400: with the dashpot matched
-- to dt (docs/accuracy.md) the restitution error at t_n/50 is 2e-5 and not yet asymptotic, its
-- sign changing near t_n/30 for the plate.)
local C = require "bilayer.test"
local collide = require "collide"
local tn = 1e-3

for _, ty in ipairs(collide.types) do
  local a, b, e = ty[1], ty[2], ty[3]
  local law = {e = e, tn = tn, mu = 0.5, kt_kn = 2 / 7}
  print(string.format("%s-%s, e_n = %.1f", a, b, e))
  local err = {}
  for k, div in ipairs{100, 200, 400} do
    local got_e, got_t = collide.head_on(a, b, law, tn / div, 0.5)
    err[k] = {math.abs(got_e - e) / e, math.abs(got_t - tn) / tn}
    if div == 100 then -- the first
      C.close(got_e, e, 1e-4, "  restitution at dt = tn/100")
      C.close(got_t, tn, 1e-3, "  contact duration at dt = tn/100")
    end
  end
  local order_e = math.log(err[1][1] / err[3][1], 2) / 2
  local order_t = math.log(err[1][2] / err[3][2], 2) / 2
  C.check(order_e > 1.7, "  restitution converges at order %.2f (errors %.2e, %.2e, %.2e)",
          order_e, err[1][1], err[2][1], err[3][1])
  C.check(order_t > 1.7, "  duration converges at order %.2f (errors %.2e, %.2e, %.2e)",
          order_t, err[1][2], err[2][2], err[3][2])
end

-- the restitution does not depend on the impact speed (linear model, unclamped)
for _, v in ipairs{0.05, 0.5, 2} do
  local got = collide.head_on("heavy", "light", {e = 0.7, tn = tn}, tn / 100, v)
  C.close(got, 0.7, 1e-3, string.format("heavy-light restitution at %.2f m/s", v))
end

-- the clamped dashpot (F_n >= 0) restitutes more and ends sooner (docs/model.md: ~0.55, ~0.86 tn)
local e_c, t_c = collide.head_on("heavy", "heavy", {e = 0.5, tn = tn, clamp = true}, tn / 200, 0.5)
print(string.format("clamped heavy-heavy, e_n = 0.5: restitution %.4f, duration %.4f tn", e_c, t_c / tn))
C.check(e_c > 0.5 and e_c < 0.6 and t_c < tn, "clamped variant: restitution above 0.5, shorter contact")
C.finish()
