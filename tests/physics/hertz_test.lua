-- The Hertz-Mindlin law (model = "hertz"): an elastic head-on collision lasts Hertz's
-- t_c = 2.87 (m*^2 / (R* E*^2 v))^(1/5) and reaches delta_max = (15 m* v^2 / (16 E* R*^(1/2)))^(2/5),
-- particle pairs and a sphere on the plate, at several speeds; with damping the restitution is
-- the law's own answer (sim:law) at every speed; oblique impacts with friction create no energy;
-- a checkpoint keeps the law.
local C = require "bilayer.test"
local collide = require "collide"
local R, dt = bilayer.paper.radius, 1e-6
local E, nu = 1e8, 0.3
local E_eff = E / (2 * (1 - nu * nu))
local masses = {heavy = bilayer.paper.heavy_mass, light = bilayer.paper.light_mass}

local function hertz(e, mu) return {model = "hertz", E = E, nu = nu, e = e, mu = mu or 0} end

local function crossing(t0, o0, t1, o1) return t0 + (t1 - t0) * (0 - o0) / (o1 - o0) end

-- A head-on collision at closing speed v: restitution, duration, largest overlap, the law.
local function head_on(a, b, law, v)
  local sim = collide.scene(a, b, law, dt, 0, masses)
  local overlap, vrel
  if b == "plate" then
    local p = sim:particle(sim:add(a, {0.025, 0.025, R + 1e-6}, {0, 0, -v}))
    overlap = function() return R - p.z end
    vrel = function() return -p.vz end
  else
    local p = sim:particle(sim:add(a, {0.02, 0.025, 0.01}, {v / 2, 0, 0}))
    local q = sim:particle(sim:add(b, {0.02 + 2 * R + 1e-6, 0.025, 0.01}, {-v / 2, 0, 0}))
    overlap = function() return 2 * R - (q.x - p.x) end
    vrel = function() return p.vx - q.vx end
  end
  local before, t_in, t_out, o_prev, t_prev, o_max = vrel(), nil, nil, overlap(), sim.time, 0
  for _ = 1, 100000 do
    sim:run{steps = 1}
    local o = overlap()
    o_max = math.max(o_max, o)
    if not t_in and o > 0 then t_in = crossing(t_prev, o_prev, sim.time, o) end
    if t_in and o <= 0 then t_out = crossing(t_prev, o_prev, sim.time, o) break end
    o_prev, t_prev = o, sim.time
  end
  sim:run{steps = 2}
  return -vrel() / before, t_out - t_in, o_max, sim:law(a, b, v)
end

local function reduced(a, b)
  if b == "plate" then return masses[a], R end
  return masses[a] * masses[b] / (masses[a] + masses[b]), R / 2
end

print(string.format("E = %g Pa, nu = %g, dt = %g s", E, nu, dt))
for _, pair in ipairs{{"heavy", "heavy"}, {"heavy", "light"}, {"light", "plate"}, {"heavy", "plate"}} do
  local a, b = pair[1], pair[2]
  local m, r = reduced(a, b)
  for _, v in ipairs{0.1, 0.5, 2} do
    local e, tc, dmax, law = head_on(a, b, hertz(1), v)
    local tc0 = 2.87 * (m * m / (r * E_eff * E_eff * v)) ^ 0.2
    local d0 = (15 * m * v * v / (16 * E_eff * math.sqrt(r))) ^ 0.4
    print(string.format("%s-%s at %.1f m/s: t_c %.4e s (Hertz %.4e), delta_max %.4e m (Hertz %.4e), e %.6f",
                        a, b, v, tc, tc0, dmax, d0, e))
    C.close(tc, tc0, 2e-3, "  contact time against Hertz's")
    C.close(law.tn, tc0, 2e-3, "  the law's own duration (sim:law) against Hertz's")
    C.close(dmax, d0, 2e-3, "  largest overlap against Hertz's")
    C.close(e, 1, 1e-3, "  elastic: the speed is restored")
  end
end

-- damped: the restitution is speed-independent and the law's own answer (sim:law(a, b).e_n).
-- Tsuji's alpha(e), LAMMPS's `damping tsuji`, restitutes more than the e given (0.616 for 0.5,
-- 0.778 for 0.7, 0.928 for 0.9); bench/hertz_lammps.sh shows LAMMPS does the same.
local tsuji = {[0.5] = 0.616, [0.7] = 0.778, [0.9] = 0.928}
for _, e_req in ipairs{0.5, 0.7, 0.9} do
  for _, pair in ipairs{{"heavy", "light"}, {"heavy", "plate"}} do
    for _, v in ipairs{0.1, 0.5, 2} do
      local e, _, _, law = head_on(pair[1], pair[2], hertz(e_req), v)
      print(string.format("%s-%s e = %.1f at %.1f m/s: restitution %.5f (the law says %.5f)",
                          pair[1], pair[2], e_req, v, e, law.e_n))
      C.close(e, law.e_n, 2e-3, "  restitution against the law's answer")
      C.close(law.e_n, tsuji[e_req], 1e-3, "  the law's answer: Tsuji's alpha(e) restitutes")
    end
  end
end

-- the law survives a checkpoint by model and field name: the restored run continues bit-identically
do
  local function run_from(sim, steps) sim:run{steps = steps} local p = sim:particle(1) return p.x, p.vx end
  local sim = collide.scene("heavy", "light", hertz(0.7, 0.5), dt, 0, masses)
  sim:add("heavy", {0.02, 0.025, 0.01}, {0.25, 0, 0})
  sim:add("light", {0.02 + 2 * R + 1e-6, 0.0251, 0.01}, {-0.25, 0, 0})
  sim:run{steps = 100} -- in contact
  local path = os.tmpname()
  sim:checkpoint(path)
  local back = bilayer.restore(path)
  os.remove(path)
  local law = back:law("heavy", "light")
  C.check(law.model == "hertz" and law.E == E and law.nu == nu and law.e == 0.7 and law.mu == 0.5,
          "restored law: model %s, E = %g, nu = %g, e = %g, mu = %g", law.model, law.E, law.nu, law.e, law.mu)
  local x1, v1 = run_from(sim, 300)
  local x2, v2 = run_from(back, 300)
  C.check(x1 == x2 and v1 == v2, "300 steps after the checkpoint, mid-contact: bit-identical")
end

-- oblique impacts with friction create no energy (rotation included)
local function kinetic(sim, ids)
  local ke = 0
  for _, i in ipairs(ids) do
    local p = sim:particle(i)
    local mass, v, w = p.species.mass, p.velocity, p.spin
    ke = ke + 0.5 * mass * (v[1]^2 + v[2]^2 + v[3]^2) + 0.2 * mass * R * R * (w[1]^2 + w[2]^2 + w[3]^2)
  end
  return ke
end
for _, e_req in ipairs{0.7, 1} do
  local worst = -math.huge
  for _, b in ipairs{"light", "plate"} do
    for _, deg in ipairs{0, 10, 30, 45, 60, 76, 85, 89} do
      for _, spin in ipairs{0, 300} do
        local sim = collide.scene("heavy", b, hertz(e_req, 0.5), dt, 0, masses)
        local th, v, ids = math.rad(deg), 0.5, nil
        if b == "plate" then
          ids = {sim:add("heavy", {0.025, 0.025, R + 1e-6}, {v * math.sin(th), 0, -v * math.cos(th)})}
        else
          local y, xj = 2 * R * math.sin(th), 0.02 + 2 * R * math.cos(th) + 1e-6
          ids = {sim:add("heavy", {0.02, 0.025, 0.01}, {v, 0, 0}), sim:add(b, {xj, 0.025 + y, 0.01}, {0, 0, 0})}
        end
        sim:particle(ids[1]).spin = {0, spin, spin / 2}
        local ke0 = kinetic(sim, ids)
        sim:run{steps = 1000}
        worst = math.max(worst, (kinetic(sim, ids) - ke0) / ke0)
      end
    end
  end
  C.check(worst <= (e_req < 1 and 0 or 1e-4),
          "e = %.1f, mu = 0.5: largest relative kinetic-energy change over 32 oblique impacts: %.3e", e_req, worst)
end
C.finish()
