-- collide.lua: binary collisions measured the way docs/model.md defines them: restitution from the
-- normal relative velocities before and after, duration from the interpolated times at which
-- the overlap becomes positive and returns to zero.
local bilayer = require "bilayer"
local M = {}

M.types = {
  {"heavy", "heavy", 0.5}, {"heavy", "light", 0.7}, {"light", "light", 0.7},
  {"heavy", "plate", 0.7}, {"light", "plate", 0.7},
}

--- A scene with the baseline species (or masses = {heavy=, light=}) and one contact law; no
--- gravity, a fixed plate.
function M.scene(a, b, law, dt, gravity, masses)
  local P = bilayer.paper
  masses = masses or {heavy = P.heavy_mass, light = P.light_mass}
  local sim = bilayer.new{box = {0.05, 0.05}, dt = dt, gravity = gravity or 0, seed = 1}
  local sp = {
    heavy = sim:species{name = "heavy", mass = masses.heavy, radius = P.radius},
    light = sim:species{name = "light", mass = masses.light, radius = P.radius},
  }
  -- every pair needs a law; the ones not under test are irrelevant but must exist
  for _, x in ipairs{"heavy", "light"} do
    for _, y in ipairs{"heavy", "light", "plate"} do sim:contact(x, y, {e = 0.9, tn = 1e-3}) end
  end
  sim:contact(a, b, law)
  sim:plate{}
  return sim, sp
end

local function crossing(t0, o0, t1, o1) return t0 + (t1 - t0) * (0 - o0) / (o1 - o0) end

--- Steps sim one step at a time through one contact (overlap() > 0 while it lasts, at most
--- max steps), then two more; returns the times the overlap crossed zero going in and out,
--- interpolated within their steps.
function M.through(sim, overlap, max)
  local t_in, t_out, o_prev, t_prev = nil, nil, overlap(), sim.time
  for _ = 1, max or 100000 do
    sim:run{steps = 1}
    local o = overlap()
    if not t_in and o > 0 then t_in = crossing(t_prev, o_prev, sim.time, o) end
    if t_in and o <= 0 then t_out = crossing(t_prev, o_prev, sim.time, o) break end
    o_prev, t_prev = o, sim.time
  end
  sim:run{steps = 2}
  return t_in, t_out
end

--- Runs a head-on collision of a with b at closing speed v; returns e, t_c.
function M.head_on(a, b, law, dt, v, masses)
  local sim = M.scene(a, b, law, dt, 0, masses)
  local R, gap = bilayer.paper.radius, 2e-5
  local overlap, vrel
  if b == "plate" then
    local i = sim:add(a, {0.025, 0.025, R + gap}, {0, 0, -v})
    local p = sim:particle(i)
    overlap = function() return R - p.z end
    vrel = function() return -p.vz end
  else
    local i = sim:add(a, {0.02, 0.025, 0.01}, {v / 2, 0, 0})
    local j = sim:add(b, {0.02 + 2 * R + gap, 0.025, 0.01}, {-v / 2, 0, 0})
    local p, q = sim:particle(i), sim:particle(j)
    overlap = function() return 2 * R - (q.x - p.x) end
    vrel = function() return p.vx - q.vx end
  end
  local before = vrel()
  local t_in, t_out = M.through(sim, overlap)
  return -vrel() / before, t_out - t_in
end

return M
