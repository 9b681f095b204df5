-- SPDX-License-Identifier: GPL-3.0-or-later
-- The energy budget of the contacts (sim:power, the power observer, sim:contacts): in a binary
-- collision the work of the dashpots and friction equals the kinetic energy lost, on the plate
-- the injected minus the dissipated work equals the change of energy, in a resting pile the
-- contact list's forces sum to the kernel's, and a steady vibrated bilayer injects what it
-- dissipates.
local T = require "bilayer.test"
local bilayer = require "bilayer"
local P = bilayer.paper
local tn = 1e-3

local function scene(dt, gravity)
  local sim = bilayer.new{box = {0.05, 0.05}, dt = dt, gravity = gravity, seed = 1}
  sim:species{name = "heavy", mass = P.heavy_mass, radius = P.radius}
  sim:species{name = "light", mass = P.light_mass, radius = P.radius}
  for _, x in ipairs{"heavy", "light"} do
    for _, y in ipairs{"heavy", "light", "plate"} do sim:contact(x, y, {e = 0.7, tn = tn}) end
  end
  return sim
end

local function mechanical(sim) local e = sim:energy() return e.total end

-- The work of a power column over the samples after the first, each standing for its step.
local function work(x, dt) local w = 0 for k = 2, #x do w = w + x[k] * dt end return w end

-- An oblique heavy-light collision with friction and spins, starting at a fraction `phase` of a
-- step: returns (energy change + dissipated work) / dissipated work, and the bound of the edges.
local function collision(dt, phase)
  local sim = scene(dt, 0)
  sim:plate{}
  local v, R = 0.5, P.radius
  local a = sim:add("heavy", {0.02, 0.025, 0.01}, {v / 2, 0.05, 0})
  local b = sim:add("light", {0.02 + 2 * R + phase * v * dt, 0.0255, 0.01}, {-v / 2, 0, 0})
  sim:particle(a).spin = {0, 0, 40}
  sim:particle(b).spin = {20, 0, -10}
  local pw = sim:observe("power", {every = 1})
  local e0 = mechanical(sim)
  sim:run{time = 2 * tn}
  local r = pw:result()
  local dissipated = work(r.dissipated, dt)
  -- each edge mistimes the dashpot's jump gamma v_n by at most dt / 2 (contact.c's edge_force)
  local m = P.heavy_mass * P.light_mass / (P.heavy_mass + P.light_mass)
  local gamma = -2 * m * math.log(0.7) / tn
  local bound = gamma * v * v * dt * (1 + 0.7 ^ 2) / 2
  return (mechanical(sim) - e0 + dissipated) / dissipated, bound / dissipated
end

print("oblique heavy-light collision with friction, by the phase of its start in the step")
local sum, worst = 0, {}
for k, dt in ipairs{tn / 100, tn / 200} do
  worst[k] = 0
  for q = 0, 7 do
    local err, bound = collision(dt, (q + 0.5) / 8)
    if dt == tn / 100 then
      T.check(math.abs(err) <= bound, "  phase %.3f: budget error %.2e of the dissipated work " ..
              "(edge bound %.2e)", (q + 0.5) / 8, err, bound)
      sum = sum + err / 8
    end
    worst[k] = math.max(worst[k], math.abs(err))
  end
end
T.check(math.abs(sum) < 1e-3, "  averaged over the phases: %.2e of the dissipated work", sum)
T.check(worst[1] / worst[2] > 1.7, "  the worst error halves with dt: %.2e at tn/100, %.2e at " ..
        "tn/200", worst[1], worst[2])

-- A sphere with spin bouncing on a vibrated frictional plate: injected - dissipated = change
print("a spinning heavy sphere on the plate, Gamma = 4, 0.3 s")
local mismatch = {}
for k, dt in ipairs{tn / 100, tn / 200} do
  local sim = scene(dt, 9.81)
  sim:plate{gamma = 4, frequency = 50}
  local i = sim:add("heavy", {0.02, 0.025, 0.002}, {0.05, 0, 0})
  sim:particle(i).spin = {0, 30, 0}
  local pw = sim:observe("power", {every = 1})
  local e0 = mechanical(sim)
  sim:run{time = 0.3}
  local r = pw:result()
  local inj, dis = work(r.injected, dt), work(r.dissipated, dt)
  mismatch[k] = (inj - dis - (mechanical(sim) - e0)) / inj
  print(string.format("  dt = tn/%d: injected %.5g J, dissipated %.5g J (friction %.3g J), " ..
                      "energy change %.3g J", math.floor(tn / dt + 0.5), inj, dis, work(r.friction, dt),
                      mechanical(sim) - e0))
end
T.check(math.abs(mismatch[1]) < 5e-3, "  mismatch %.2e of the injected work at tn/100",
        mismatch[1])
T.check(math.abs(mismatch[2]) < math.abs(mismatch[1]),
        "  smaller at tn/200: %.2e", mismatch[2])

-- A row of three heavy spheres on a fixed plate under gravity, the outer two closing on the
-- middle one: a third of a contact time later the contact list's forces, summed per particle
-- with gravity, are the kernel's (p.force), the coordination is (1 + 2 + 1) / 3, the plate's
-- force is the particles' total force less their weight, and it injects nothing.
print("a row of three heavy spheres on a fixed plate, in contact")
do
  local sim = scene(tn / 100, 9.81)
  local plate = sim:plate{}
  local R = P.radius
  for k = 0, 2 do sim:add("heavy", {0.02 + 2 * R * k, 0.025, R * 0.9999}, {0.02 * (1 - k), 0, 0}) end
  sim:run{steps = 30}
  local sum = {}
  for _, c in ipairs(sim:contacts()) do
    for _, e in ipairs(c.plate and {{c.i, 1}} or {{c.i, 1}, {c.j, -1}}) do
      sum[e[1]] = sum[e[1]] or {0, 0, 0}
      for a = 1, 3 do sum[e[1]][a] = sum[e[1]][a] + e[2] * c.force[a] end
    end
  end
  local worst, m, total = 0, P.heavy_mass, {0, 0, 3 * P.heavy_mass * 9.81}
  for i = 1, 3 do
    local f = sim:particle(i).force
    for a = 1, 3 do total[a] = total[a] + f[a] end
    sum[i][3] = sum[i][3] - m * 9.81
    for a = 1, 3 do worst = math.max(worst, math.abs(f[a] - sum[i][a])) end
  end
  T.check(worst < 1e-12 * m * 9.81, "  contact forces + gravity = p.force to %.1e N", worst)
  T.near(sim:coordination().heavy, 4 / 3, 1e-12, "  heavy coordination")
  local pw = sim:power()
  local dev = 0 -- pair forces cancel: the plate's force is the total force less gravity
  for a = 1, 3 do dev = math.max(dev, math.abs(pw.plate_force[a] - total[a])) end
  T.check(dev < 1e-12 * m * 9.81, "  plate force %.6g N = sum of p.force + weight to %.1e N",
          pw.plate_force[3], dev)
  T.near(plate.force[3], pw.plate_force[3], 1e-12, "  plate.force agrees")
  T.check(pw.plate_contacts == 3 and pw.contacts == 2, "  %d plate contacts, %d pairs",
          pw.plate_contacts, pw.contacts)
  T.check(pw.injected == 0 and plate.power == 0, "  a fixed plate injects %g W", pw.injected)
end

-- A small vibrated bilayer (the baseline's species and laws, 12 x 12 heavy), after a transient:
-- the mean injected power equals the mean dissipated one plus the energy's drift; with the
-- heavy layer glued the plate injects through the glued particles.
for _, glued in ipairs{false, true} do
  print(string.format("a 12 x 12 bilayer at Gamma = 2, c = 0.2%s: 0.3 s after 0.3 s",
                      glued and ", heavy layer glued" or ""))
  local sim, heavy = bilayer.baseline{c = 0.2, nx = 12, ny = 12}
  if glued then heavy:glue() end
  sim:run{time = 0.3}
  local e0, t0 = mechanical(sim), sim.time
  local pw = sim:observe("power", {every = 1})
  sim:run{time = 0.3}
  local r = pw:result()
  local dt, span = sim.dt, sim.time - t0
  local inj, dis = work(r.injected, dt), work(r.dissipated, dt)
  local de = mechanical(sim) - e0
  print(string.format("  injected %.4g W, dissipated %.4g W (dashpot %.4g, friction %.4g), " ..
                      "dE/dt %.3g W", inj / span, dis / span, work(r.dashpot, dt) / span,
                      work(r.friction, dt) / span, de / span))
  T.check(inj > 0 and math.abs(inj - dis - de) < 5e-3 * inj,
          "  budget mismatch %.2e of the injected work", (inj - dis - de) / inj)
end

-- Reading the contacts never changes the run: the same bilayer with the contacts and power
-- observers (every step) and sim:contacts() between runs ends in the same state, bit for bit.
print("the same run with and without the contact observers")
local function final_state(observe)
  local sim = bilayer.baseline{c = 0.2, nx = 8, ny = 8, seed = 5}
  if observe then
    sim:observe("power", {every = 1})
    sim:observe("contacts", {every = 3})
  end
  sim:run{time = 0.02}
  if observe then local _ = sim:contacts(), sim:power(), sim:particle(1).force end
  sim:run{time = 0.02}
  local x, y, z, vx, vy, vz = sim:state()
  local t = {}
  for i = 1, #x do t[#t + 1] = string.format("%a %a %a %a %a %a", x[i], y[i], z[i], vx[i], vy[i], vz[i]) end
  return table.concat(t, ";")
end
T.check(final_state(false) == final_state(true), "  identical final states")
T.finish()
