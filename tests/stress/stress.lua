-- stress.lua: drives the engine to its edges along each stress axis and records what happens:
-- binary collisions (restitution e_n and duration t_n against the targets), energy created in
-- oblique impacts, energy drift of an elastic gas, and a vibrated bilayer in a small box (light
-- F, top height, guard outcome). Prints one markdown table (docs/stability.md quotes it).
-- short=true: a few points per axis, short runs, and assertions (the ctest version).
--   bilayer scenario tests/stress/stress.lua [short=false] [table=stability_table.md]
--     (LUA_PATH=tests/lib/?.lua)
local collide = require "collide"
local C = require "check"
local short = param("short", false)
local table_file = param("table", "none")
local P = bilayer.paper
local tn, R = P.tn, P.radius

local rows = {"| axis | value | e_n error (rel.) | t_n error (rel.) | other check | bilayer F (light) | bilayer outcome |",
              "| --- | --- | --- | --- | --- | --- | --- |"}
local function row(axis, value, e_err, t_err, other, F, outcome)
  local function g(x) return type(x) == "number" and string.format("%.2e", x) or (x or "-") end
  rows[#rows + 1] = string.format("| %s | %s | %s | %s | %s | %s | %s |", axis, value, g(e_err),
                                  g(t_err), other or "-", F or "-", outcome or "-")
  print(rows[#rows])
end

-- A head-on binary collision (type a-b) with the law's targets; relative errors.
local function binary(a, b, e, dt, masses)
  local ok, got_e, got_t = pcall(collide.head_on, a, b, {e = e, tn = tn, mu = 0.5}, dt, 0.5, masses)
  if not ok then return nil, nil, got_e end
  return math.abs(got_e - e) / math.max(e, 1e-12), math.abs(got_t - tn) / tn
end

-- The vibrated bilayer in a 24 x 24 box (576 heavy, ~116 light): light F after a transient,
-- the highest particle, and whether the guards stopped it. Guards warn, then the run says.
local function bilayer_run(o, time)
  time = time or (short and 0.3 or 3)
  o.nx, o.ny = o.nx or 24, o.ny or 24
  local ok, sim, heavy, light = pcall(bilayer.baseline, o)
  if not ok then return "-", "refused: " .. tostring(sim):gsub("^.-: ", "") end
  local v = sim:observe("velocity", {species = light, start = time / 3})
  local top = 0
  local ran, err = pcall(sim.run, sim, {time = time, interval = 0.01, callback = function(s)
    local _, _, z = s:state()
    for i = 1, #z do if z[i] > top then top = z[i] end end
  end})
  local r = v:result()
  local F = r.F_h == r.F_h and string.format("%.2f +- %.2f", r.F_h, r.F_h_err) or "-"
  if not ran then return F, "stopped: " .. tostring(err):gsub("^.-: ", ""):sub(1, 120) end
  return F, string.format("ran %g s, top %.1f mm", time, top * 1e3)
end

-- The largest relative kinetic energy change of oblique light-heavy and light-plate impacts.
local function oblique_gain(mu, e)
  local worst = -math.huge
  for _, b in ipairs{"heavy", "plate"} do
    for _, deg in ipairs{10, 45, 76, 85} do
      local sim = collide.scene("light", b, {e = e, tn = tn, mu = mu, kt_kn = 2 / 7}, tn / 100)
      local th, v = math.rad(deg), 0.5
      local ids
      if b == "plate" then
        ids = {sim:add("light", {0.025, 0.025, R + 1e-5}, {v * math.sin(th), 0, -v * math.cos(th)})}
      else
        ids = {sim:add("light", {0.02, 0.025, 0.01}, {v, 0, 0}),
               sim:add("heavy", {0.02 + 2 * R * math.cos(th) + 1e-5, 0.025 + 2 * R * math.sin(th), 0.01}, {0, 0, 0})}
      end
      local function ke()
        local k = 0
        for _, i in ipairs(ids) do
          local p = sim:particle(i)
          local m, w, u = p.species.mass, p.spin, p.velocity
          k = k + 0.5 * m * (u[1]^2 + u[2]^2 + u[3]^2) + 0.2 * m * R * R * (w[1]^2 + w[2]^2 + w[3]^2)
        end
        return k
      end
      local k0 = ke()
      sim:run{steps = 400}
      worst = math.max(worst, (ke() - k0) / k0)
    end
  end
  return worst
end

-- An elastic frictionless gas (no gravity): the largest relative energy excursion over steps.
local function elastic_gas(dt, steps, n_side)
  n_side = n_side or 8
  local L = n_side * 3.2e-3
  local sim = bilayer.new{box = {L, L}, dt = dt, gravity = 0, seed = 3}
  local s = sim:species{name = "gas", mass = P.light_mass, radius = R}
  sim:contact(s, s, {e = 1, tn = tn, mu = 0})
  sim:contact(s, "plate", {e = 1, tn = tn, mu = 0})
  local rng = 12345
  local function u() rng = (1103515245 * rng + 12345) % 2147483648; return rng / 2147483648 end
  for iy = 0, n_side - 1 do
    for ix = 0, n_side - 1 do
      sim:add(s, {(ix + 0.5) * L / n_side, (iy + 0.5) * L / n_side, 0.01},
              {0.2 * (u() - 0.5), 0.2 * (u() - 0.5), 0})
    end
  end
  local e = sim:observe("energy", {interval = steps * dt / 100})
  local t0 = bilayer.clock()
  sim:run{steps = steps}
  local r, worst = e:result(), 0
  for k = 1, #r.total do worst = math.max(worst, math.abs(r.total[k] - r.total[1]) / r.total[1]) end
  return worst, bilayer.clock() - t0, sim.n
end

print(string.format("stress suite (%s)", short and "short" or "full"))

-- time step: t_n / 200 ... t_n / 5 (the engine refuses dt > t_n / 10)
for _, k in ipairs(short and {100, 20, 5} or {200, 100, 50, 20, 10, 5}) do
  local dt = tn / k
  local e_err, t_err, msg = binary("heavy", "heavy", 0.5, dt)
  local gas = e_err and string.format("gas energy %.1e (1e4 steps)", (elastic_gas(dt, 10000))) or nil
  local F, outcome = bilayer_run{dt = dt}
  row("dt", "t_n/" .. k, e_err or ("refused: " .. tostring(msg):gsub("^.-: ", "")), t_err, gas, F, outcome)
  if short and k == 100 then C.check(e_err < 1e-3, "dt = t_n/100: e_n error %.2e < 1e-3", e_err) end
  if short and k == 5 then C.check(not e_err and tostring(msg):find("t_n/10") ~= nil or
                                   tostring(msg):find("tn") ~= nil, "dt = t_n/5 refused: %s", tostring(msg)) end
end

-- restitution 0.05 ... 1 (every collision type)
for _, e in ipairs(short and {0.05, 1} or {0.05, 0.1, 0.3, 0.5, 0.7, 0.9, 1}) do
  local e_err, t_err = binary("light", "light", e, tn / 100)
  local F, outcome = bilayer_run{e = e, e_hh = e}
  row("e_n", e, e_err, t_err, nil, F, outcome)
  if short then C.check(e_err < 2e-3, "e_n = %g: restitution error %.2e < 2e-3", e, e_err) end
end

-- friction 0 ... 2
for _, mu in ipairs(short and {0, 2} or {0, 0.25, 0.5, 1, 2}) do
  local gain = oblique_gain(mu, 0.7)
  local F, outcome = bilayer_run{mu = mu}
  row("mu", mu, nil, nil, string.format("oblique impacts: largest energy change %+.1e", gain), F, outcome)
  if short then C.check(gain <= 1e-12, "mu = %g: no energy created in oblique impacts (%.1e)", mu, gain) end
end

-- mass ratio light/heavy 0.01 ... 100 (light-heavy collisions with the pair's reduced mass)
for _, q in ipairs(short and {0.01, 100} or {0.01, 0.1, 0.2476, 1, 10, 100}) do
  local e_err, t_err = binary("light", "heavy", 0.7, tn / 100,
                              {heavy = P.heavy_mass, light = q * P.heavy_mass})
  local F, outcome = bilayer_run{mass_ratio = q}
  row("M/m", q, e_err, t_err, nil, F, outcome)
  if short then C.check(e_err < 1e-3, "M/m = %g: restitution error %.2e < 1e-3", q, e_err) end
end

-- drive Gamma 2 ... 6 (mixing, particles thrown high)
for _, g in ipairs(short and {6} or {2, 3, 4, 5, 6}) do
  local F, outcome = bilayer_run{gamma = g}
  row("Gamma", g, nil, nil, nil, F, outcome)
  if short then C.check(outcome:find("^ran") ~= nil, "Gamma = %g: %s", g, outcome) end
end

-- initial overlaps: two light spheres at rest pushed into each other by f R (no gravity) are
-- released; the separation speed against the linear spring-dashpot's exact solution
for _, f in ipairs(short and {0.2, 0.6} or {0.01, 0.05, 0.1, 0.2, 0.6}) do
  local sim = collide.scene("light", "light", {e = 0.7, tn = tn, mu = 0.5}, tn / 100)
  local i = sim:add("light", {0.02, 0.025, 0.01}, {0, 0, 0})
  local j = sim:add("light", {0.02 + 2 * R + 1e-4, 0.025, 0.01}, {0, 0, 0})
  sim:particle(j).position = {0.02 + 2 * R - f * R, 0.025, 0.01}
  local law = sim:law("light", "light")
  local meff = P.light_mass / 2
  local beta, w0sq = law.gamma / (2 * meff), law.kn / meff
  local w = math.sqrt(w0sq - beta * beta)
  local ts = (math.pi - math.atan(w / beta)) / w
  local v_exact = f * R * (w + beta * beta / w) * math.exp(-beta * ts) * math.sin(w * ts)
  local ok, err = pcall(sim.run, sim, {steps = 300})
  local p, q = sim:particle(i), sim:particle(j)
  if ok then
    local v = q.vx - p.vx
    row("overlap", string.format("%g R", f), nil, nil,
        string.format("release speed %.5g m/s, exact %.5g (rel. %.1e)", v, v_exact,
                      math.abs(v - v_exact) / v_exact), nil, "ran")
    if short then C.check(math.abs(v - v_exact) / v_exact < 2e-3, "overlap %g R: release speed %.5g vs %.5g", f, v, v_exact) end
  else
    row("overlap", string.format("%g R", f), nil, nil, nil, nil, "stopped: " .. tostring(err):gsub("^.-: ", ""):sub(1, 120))
    if short then C.check(f > 0.5 and tostring(err):find("overlap") ~= nil, "overlap %g R stopped by the guard: %s", f, tostring(err)) end
  end
end

-- what the guards stop: a particle thrown at 50 m/s (speed guard, 10 m/s), a non-finite velocity
for _, case in ipairs{{"speed", 50}, {"non-finite", 0 / 0}} do
  local sim, heavy, light = bilayer.baseline{nx = 16, ny = 16}
  sim:guards{checkpoint = "stress_guard.ck.h5"}
  sim:run{steps = 100}
  local ok, err = pcall(function() sim:particle(sim.n).velocity = {case[2], 0, 0} end)
  if ok then ok, err = pcall(sim.run, sim, {steps = 200}) end
  row("guards", case[1], nil, nil, nil, nil, ok and "ran (not stopped)" or
      ("stopped: " .. tostring(err):gsub("^.-: ", ""):sub(1, 140)))
  if short then C.check(not ok, "%s: refused or stopped: %s", case[1], tostring(err)) end
end

-- a densely packed light layer
for _, c in ipairs{1} do
  local F, outcome = bilayer_run{c = c}
  row("coverage", c, nil, nil, nil, F, outcome)
  if short then C.check(outcome:find("^ran") ~= nil, "c = 1: %s", outcome) end
end

-- long runs: the elastic gas over 1e7 steps (short: 1e6)
local steps = short and 1000000 or 10000000
local worst, wall, n = elastic_gas(tn / 100, steps, short and 4 or 8)
row("long run", string.format("%.0e steps", steps), nil, nil,
    string.format("elastic gas (%d particles): largest energy excursion %.1e, %.0f s", n, worst, wall), nil, "ran")
if short then C.check(worst < 1e-3, "%.0e steps: energy excursion %.1e < 1e-3", steps, worst) end

if table_file ~= "none" then
  local f = assert(io.open(table_file, "w"))
  f:write(table.concat(rows, "\n"), "\n")
  f:close()
end
C.finish()
