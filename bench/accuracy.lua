-- accuracy.lua: error against cost for one time step dt = tn/div: binary-collision
-- restitution and duration errors (averaged over 8 phases of the step), the energy drift of
-- an elastic dense gas over 0.5 s, and the wall time per simulated second of the baseline.
-- Prints one line "ACCURACY div e_err_hh e_err_hl t_err drift wall_per_s".
--   bilayer scenario bench/accuracy.lua div=100
local here = (arg and arg[0] or ""):match("^(.*)/[^/]*$") or "."
package.path = here .. "/../tests/lib/?.lua;" .. here .. "/../tests/physics/?.lua;" .. package.path
local collide = require "collide"
local div = param("div", 100)
local tn = 1e-3
local dt = tn / div

local function binary(a, b, e)
  local err_e, err_t = 0, 0
  for k = 0, 7 do -- the gap moves the contact start through one step
    local sim = collide.scene(a, b, {e = e, tn = tn, mu = 0.5}, dt)
    local R = bilayer.paper.radius
    local v = 0.5
    local gap = 2e-5 + k / 8 * v * dt
    local i = sim:add(a, {0.02, 0.025, 0.01}, {v / 2, 0, 0})
    local j = sim:add(b, {0.02 + 2 * R + gap, 0.025, 0.01}, {-v / 2, 0, 0})
    local p, q = sim:particle(i), sim:particle(j)
    local t_in, t_out, o_prev, t_prev
    local function ov() return 2 * R - (q.x - p.x) end
    o_prev, t_prev = ov(), sim.time
    while not t_out do
      sim:run{steps = 1, progress = false}
      local o = ov()
      if not t_in and o > 0 then t_in = t_prev + (sim.time - t_prev) * (-o_prev) / (o - o_prev) end
      if t_in and o <= 0 then t_out = t_prev + (sim.time - t_prev) * (-o_prev) / (o - o_prev) end
      o_prev, t_prev = o, sim.time
    end
    sim:run{steps = 2, progress = false}
    err_e = err_e + math.abs((q.vx - p.vx) / v - e) / e / 8
    err_t = err_t + math.abs((t_out - t_in) - tn) / tn / 8
  end
  return err_e, err_t
end

local eh, th = binary("heavy", "heavy", 0.5)
local el = binary("heavy", "light", 0.7)

-- elastic dense gas: largest |E - E0| / E0 and the drift (least-squares slope) over 0.5 s
local M, R = bilayer.paper.light_mass, bilayer.paper.radius
local gas = bilayer.new{box = {0.045, 0.045}, dt = dt, gravity = 0, seed = 3}
local s = gas:species{name = "gas", mass = M, radius = R}
gas:contact(s, s, {e = 1, tn = tn, mu = 0}); gas:contact(s, "plate", {e = 1, tn = tn, mu = 0})
math.randomseed(4)
for iy = 0, 13 do
  for ix = 0, 13 do
    gas:add(s, {(ix + 0.5) * 0.045 / 14, (iy + 0.5) * 0.045 / 14, 0.01},
            {0.2 * (math.random() - 0.5), 0.2 * (math.random() - 0.5), 0})
  end
end
local en = gas:observe("energy", {interval = 0.0025})
gas:run{time = 0.5, progress = false}
local r = en:result()
local n, st, se, stt, ste, worst = #r.time, 0, 0, 0, 0, 0
for k = 1, n do
  local t, E = r.time[k], r.total[k]
  worst = math.max(worst, math.abs(E - r.total[1]) / r.total[1])
  st, se, stt, ste = st + t, se + E, stt + t * t, ste + t * E
end
local drift = math.abs((n * ste - st * se) / (n * stt - st * st) * 0.5) / r.total[1]

-- the baseline's cost: wall seconds per simulated second, after a short settle
local sim = bilayer.baseline{dt = dt}
sim:run{time = 0.3, progress = false}
local t0 = bilayer.clock()
local steps = math.floor(0.1 / dt + 0.5)
sim:run{steps = steps, progress = false}
local wall = (bilayer.clock() - t0) / (steps * dt)
print(string.format("ACCURACY %d %.3e %.3e %.3e %.3e %.3e %.3e", div, eh, el, th, worst, drift, wall))
