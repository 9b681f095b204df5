-- e_n = 1, no gravity, no friction, a dense periodic gas (one layer, horizontal velocities):
-- total energy (kinetic + elastic) changes by less than 1e-4 relative over 1e5 steps, with no
-- systematic drift, and the error shrinks as dt^2. Momentum is conserved to round-off.
local C = require "bilayer.test"
local tn, R, m = 1e-3, 1.5e-3, 22.9e-6

local function gas(dt)
  local sim = bilayer.new{box = {0.045, 0.045}, dt = dt, gravity = 0, seed = 3}
  local s = sim:species{name = "gas", mass = m, radius = R}
  sim:contact(s, s, {e = 1, tn = tn, mu = 0})
  sim:contact(s, "plate", {e = 1, tn = tn, mu = 0})
  local rng = 12345
  local function u() rng = (1103515245 * rng + 12345) % 2147483648; return rng / 2147483648 end
  for iy = 0, 13 do
    for ix = 0, 13 do -- 196 particles, 2D packing ~0.48
      local v = 0.2
      sim:add(s, {(ix + 0.5) * 0.045 / 14, (iy + 0.5) * 0.045 / 14, 0.01},
              {v * (u() - 0.5), v * (u() - 0.5), 0})
    end
  end
  return sim
end

local function run(dt, steps)
  local sim = gas(dt)
  local e = sim:observe("energy", {interval = steps * dt / 200})
  local P0 = {0, 0}
  local _, _, _, vx, vy = sim:state()
  for i = 1, #vx do P0[1], P0[2] = P0[1] + m * vx[i], P0[2] + m * vy[i] end
  sim:run{steps = steps}
  local r = e:result()
  local E0, worst = r.total[1], 0
  -- least-squares slope of E(t): the systematic drift over the run
  local n, st, se, stt, ste = #r.time, 0, 0, 0, 0
  for k = 1, n do
    local t, E = r.time[k], r.total[k]
    worst = math.max(worst, math.abs(E - E0) / E0)
    st, se, stt, ste = st + t, se + E, stt + t * t, ste + t * E
  end
  local slope = (n * ste - st * se) / (n * stt - st * st)
  local drift = math.abs(slope * r.time[n]) / E0
  _, _, _, vx, vy = sim:state()
  local P = {0, 0}
  for i = 1, #vx do P[1], P[2] = P[1] + m * vx[i], P[2] + m * vy[i] end
  local dP = math.sqrt((P[1] - P0[1])^2 + (P[2] - P0[2])^2) / (m * 0.1 * #vx)
  return worst, drift, dP, sim:stats()
end

local w1, d1, p1, st = run(tn / 100, 100000)
print(string.format("dt = tn/100, 1e5 steps: %d list rebuilds, %.0f pairs in the list", st.rebuilds, st.list_pairs))
C.check(w1 < 1e-4, "dt = tn/100: largest |E - E0|/E0 over 1e5 steps = %.2e (< 1e-4)", w1)
C.check(d1 < 0.2 * w1, "dt = tn/100: systematic drift over the run %.2e, small against the fluctuation", d1)
C.check(p1 < 1e-12, "momentum change (relative to N m v_rms): %.1e", p1)
-- the same simulated time at half the step
local w2, d2 = run(tn / 200, 200000)
local order = math.log(w1 / w2, 2)
C.check(order > 1.6 and order < 2.5, "energy error at dt = tn/200: %.2e (drift %.2e); order %.2f (dt^2 expected)", w2, d2, order)
C.finish()
