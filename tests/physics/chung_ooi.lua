-- SPDX-License-Identifier: GPL-3.0-or-later
-- chung_ooi.lua: the eight impact tests of Chung & Ooi, Granular Matter 13 (2011) 643, shared by
-- tests/physics/chung_ooi_*_test.lua: the materials, the two laws for a pair of materials, one
-- impact run through the simulator, and the references it is compared with:
--   reference(): the stated law itself (normal force, Cundall-Strack spring with its Coulomb cap)
--                integrated through the contact with 10000 midpoint steps, independently of the
--                engine's kernel: what the simulator converges to as dt -> 0;
--   walton():    the rigid-body limit (Walton; Chung & Ooi's analytic curves) of an oblique
--                impact: gross sliding, where it is exact for any law, or rolling at the end.
-- docs/verification.md shows the curves; write=DIR writes their data.
local bilayer = require "bilayer"
local M = {}

M.write = param("write", "")

-- Chung & Ooi's materials (Young's modulus Pa, Poisson's ratio, density kg/m^3)
M.materials = {
  glass = {E = 4.8e10, nu = 0.20, rho = 2800},
  limestone = {E = 2.0e10, nu = 0.25, rho = 2500},
  al_alloy = {E = 7.0e10, nu = 0.33, rho = 2700},
  mg_alloy = {E = 4.0e10, nu = 0.35, rho = 1800},
  al_oxide = {E = 3.8e11, nu = 0.23, rho = 4000},
  cast_iron = {E = 1.0e11, nu = 0.25, rho = 7000},
  nylon = {E = 2.5e9, nu = 0.40, rho = 1000},
  copper = {E = 1.2e11, nu = 0.35, rho = 8900},
}

function M.mass(mat, R) return M.materials[mat].rho * 4 / 3 * math.pi * R ^ 3 end

-- E* and G* of a pair of materials; b = nil is the rigid plane.
function M.moduli(a, b)
  local A, B = M.materials[a], b and M.materials[b]
  local Ga = A.E / (2 * (1 + A.nu))
  local e_inv, g_inv = (1 - A.nu ^ 2) / A.E, (2 - A.nu) / Ga
  if B then
    e_inv = e_inv + (1 - B.nu ^ 2) / B.E
    g_inv = g_inv + (2 - B.nu) / (B.E / (2 * (1 + B.nu)))
  end
  return 1 / e_inv, 1 / g_inv
end

-- The law's hertz model takes one material (E, nu) for both bodies, E* = E / (2 (1 - nu^2)),
-- G* = E / (4 (2 - nu) (1 + nu)). Two parameters fix E* and G*, so any pair (the rigid plane
-- included) is one equivalent material: G*/E* = (1 - nu) / (2 (2 - nu)) gives nu.
function M.equivalent(a, b)
  local Es, Gs = M.moduli(a, b)
  local r = Gs / Es
  local nu = (1 - 4 * r) / (1 - 2 * r)
  return 2 * (1 - nu * nu) * Es, nu, Es, Gs
end

-- Tsuji's damping coefficient as docs/contact_laws.md states it (e = 1: none).
function M.tsuji(e)
  if e >= 1 then return 0 end
  return 1.2728 - 4.2783 * e + 11.087 * e ^ 2 - 22.348 * e ^ 3 + 27.467 * e ^ 4 - 18.022 * e ^ 5 +
           4.8218 * e ^ 6
end

-- A pair: body 1 and body 2 (b2 = nil: the plate), each {mat=, R=}. Reduced mass and radius.
function M.pair(b1, b2)
  local m1 = M.mass(b1.mat, b1.R)
  local p = {m1 = m1, I1 = 0.4 * m1 * b1.R ^ 2, R1 = b1.R, mat1 = b1.mat}
  if b2 then
    p.m2 = M.mass(b2.mat, b2.R)
    p.I2, p.R2, p.mat2 = 0.4 * p.m2 * b2.R ^ 2, b2.R, b2.mat
    p.m, p.Rs = m1 * p.m2 / (m1 + p.m2), b1.R * b2.R / (b1.R + b2.R)
  else
    p.m, p.Rs = m1, b1.R
  end
  return p
end

-- Hertz's elastic head-on impact at closing speed v: delta_max, t_c, F_max. t_c is exact:
-- 2 delta_max / v times int_0^1 dx / sqrt(1 - x^(5/2)) = (2/5) B(2/5, 1/2) = 1.471641
-- (Chung & Ooi's 2.87 (m*^2 / (R* E*^2 v))^(1/5) rounds its prefactor: 6.3e-4 long).
function M.hertz_analytic(p, v)
  local Es = M.moduli(p.mat1, p.mat2)
  local K = 4 / 3 * Es * math.sqrt(p.Rs)
  local dmax = (15 * p.m * v * v / (16 * Es * math.sqrt(p.Rs))) ^ 0.4
  return dmax, 2 * 1.471641 * dmax / v, K * dmax ^ 1.5
end

-- The two laws for pair p: the sim:contact table and the force functions of the reference.
-- linear: t_n is Hertz's contact time at the test's speed (the same duration), k_t = 2/7 k_n.
function M.law(kind, p, o)
  local e, mu = o.e or 1, o.mu or 0
  if kind == "hertz" then
    local E, nu, Es, Gs = M.equivalent(p.mat1, p.mat2)
    local K = 4 / 3 * Es * math.sqrt(p.Rs)
    local eta = M.tsuji(e) * math.sqrt(p.m * K)
    return {model = "hertz", E = E, nu = nu, e = e, mu = mu}, {
      -- a midpoint stage may step just past the end: no overlap there is no force
      fn = function(xi, xd) xi = math.max(xi, 0) return K * xi ^ 1.5 + eta * xi ^ 0.25 * xd end,
      kt = function(xi) return 8 * Gs * math.sqrt(p.Rs * math.max(xi, 0)) end,
      mu = mu, elastic = function(xi) return K * xi ^ 1.5 end,
    }
  end
  local tn = o.tn
  local le = math.log(e)
  local kn = p.m * (math.pi ^ 2 + le * le) / tn ^ 2
  local gamma = -2 * p.m * le / tn
  local kt = 2 / 7 * kn
  return {e = e, tn = tn, mu = mu, kt_kn = 2 / 7}, {
    fn = function(xi, xd) return kn * xi + gamma * xd end,
    kt = function() return kt end,
    mu = mu, elastic = function(xi) return kn * xi end,
  }
end

local reference_pair -- two spheres, below

-- The stated law through one contact, as the ODE it is (no time step of the engine's):
-- overlap xi, its rate, the tangential spring zeta (zeta' = slip velocity u, truncated to
-- mu |F_n| / k_t), the impulses. Velocities as in M.impact: u = vt + a1 w1 + a2 w2, lever arms
-- a_i = R_i (1 - xi / (R1 + R2)) (R - xi against the plate), as the kernel's.
-- Returns {vn=, vt1=, vt2=, w1=, w2=, tc=, xi_max=, trace={t, F}..., slides=, pulled=}: after
-- the contact; slides: Coulomb's cap held throughout; pulled: F_n < 0 at some step.
function M.reference(p, f, o)
  if p.m2 and not o.fixed_normal then return reference_pair(p, f, o) end
  local n = o.n or 10000
  local h = o.t_est * 1.5 / n
  local plate = p.m2 == nil
  local inv_m = 1 / p.m1 + (plate and 0 or 1 / p.m2)
  local s = plate and p.R1 or p.R1 + p.R2
  local vt0, w10, w20 = o.vt or 0, o.w1 or 0, o.w2 or 0
  local function deriv(xi, xd, zeta, jt, l1, l2)
    local fn = f.fn(xi, xd)
    local ft, fmax = -f.kt(xi) * zeta, f.mu * math.abs(fn)
    if math.abs(ft) > fmax then ft = (ft > 0 and 1 or -1) * fmax end -- within a step too
    local a1 = plate and p.R1 - xi or p.R1 * (1 - xi / s)
    local a2 = plate and 0 or p.R2 * (1 - xi / s)
    local u = vt0 + jt * inv_m + a1 * (w10 + l1 / p.I1) + (plate and 0 or a2 * (w20 + l2 / p.I2))
    return xd, -fn * inv_m, u, ft, a1 * ft, a2 * ft, fn, math.abs(fn)
  end
  local xi, xd, zeta, jt, l1, l2, jn, t, xi_max = 0, o.vn, 0, 0, 0, 0, 0, 0, 0
  local trace, pulled, jabs = {}, false, 0
  for k = 1, 4 * n do
    local d1, d2, d3, d4, d5, d6 = deriv(xi, xd, zeta, jt, l1, l2)
    local q = h / 2
    local e1, e2, e3, e4, e5, e6, e7, e8 =
      deriv(xi + q * d1, xd + q * d2, zeta + q * d3, jt + q * d4, l1 + q * d5, l2 + q * d6)
    local nxi = xi + h * e1
    if nxi <= 0 then -- the contact ends within this step: its last fraction
      local frac = xi / (xi - nxi)
      xd, jt, l1, l2, jn = xd + frac * h * e2, jt + frac * h * e4, l1 + frac * h * e5,
                           l2 + frac * h * e6, jn + frac * h * e7
      jabs = jabs + frac * h * e8
      t = t + frac * h
      break
    end
    xi, xd, zeta, jt, l1, l2, jn = nxi, xd + h * e2, zeta + h * e3, jt + h * e4, l1 + h * e5,
                                   l2 + h * e6, jn + h * e7
    jabs, t = jabs + h * e8, t + h
    local fnow = f.fn(xi, xd)
    local fmax, kt = f.mu * math.abs(fnow), f.kt(xi)
    if kt * math.abs(zeta) > fmax then zeta = (zeta > 0 and 1 or -1) * fmax / kt end
    if fnow < 0 then pulled = true end
    xi_max = math.max(xi_max, xi)
    if k % 10 == 0 then trace[#trace + 1] = {t, f.elastic(xi)} end
    assert(k < 4 * n, "reference: the contact did not end")
  end
  local r = {vn = -xd, tc = t, xi_max = xi_max, trace = trace, jn = jn, jt = jt, pulled = pulled}
  -- gross sliding throughout: the tangential impulse is mu int |F_n| dt (to 1e-3)
  r.slides = math.abs(jt) >= (1 - 1e-3) * f.mu * jabs
  r.vt1 = vt0 + jt / p.m1
  r.vt2 = plate and 0 or -jt / p.m2
  r.w1 = w10 + l1 / p.I1
  r.w2 = plate and 0 or w20 + l2 / p.I2
  r.u = r.vt1 - r.vt2 + p.R1 * r.w1 + (plate and 0 or p.R2 * r.w2)
  return r
end

-- Two spheres: the same law in the plane of the impact, where the line of centres turns as the
-- spheres pass each other (by v_t t_c / (R1 + R2), 1e-2 rad in test 8: a first-order change of
-- the tangential impulse that a fixed normal would miss). Positions and velocities in the lab
-- frame (x the initial normal, y the tangent, spins about z), read as M.impact reads them.
function reference_pair(p, f, o) -- the local declared above M.reference
  local n = o.n or 10000
  local h = o.t_est * 1.5 / n
  local s = p.R1 + p.R2
  local function deriv(y, d) -- d = the derivatives of y; returns the overlap and F_n
    local dx, dy = y[1], y[2]
    local r = math.sqrt(dx * dx + dy * dy)
    local nx, ny = dx / r, dy / r
    local tx, ty = -ny, nx
    local xi = s - r
    local rvx, rvy = y[3] - y[5], y[4] - y[6]
    local xd = rvx * nx + rvy * ny
    local a1, a2 = p.R1 * r / s, p.R2 * r / s
    local u = rvx * tx + rvy * ty + a1 * y[7] + a2 * y[8]
    local fn = f.fn(xi, xd)
    local ft, fmax = -f.kt(xi) * y[9], f.mu * math.abs(fn)
    if math.abs(ft) > fmax then ft = (ft > 0 and 1 or -1) * fmax end
    local fx, fy = -fn * nx + ft * tx, -fn * ny + ft * ty -- on sphere 1
    d[1], d[2], d[3], d[4], d[5], d[6] = -rvx, -rvy, fx / p.m1, fy / p.m1, -fx / p.m2, -fy / p.m2
    d[7], d[8], d[9], d[10], d[11], d[12] = a1 * ft / p.I1, a2 * ft / p.I2, u, ft, fn, math.abs(fn)
    return xi, fn
  end
  local y = {s, 0, o.vn - (o.v2n or 0), o.vt or 0, -(o.v2n or 0), 0, o.w1 or 0, o.w2 or 0, 0, 0, 0, 0}
  local d1, d2, mid, nxt, scratch = {}, {}, {}, {}, {}
  local t, xi_max, pulled, trace = 0, 0, false, {}
  for k = 1, 4 * n do
    local xi0 = deriv(y, d1)
    for k = 1, 12 do mid[k] = y[k] + h / 2 * d1[k] end
    deriv(mid, d2)
    for k = 1, 12 do nxt[k] = y[k] + h * d2[k] end
    local xi, fn = deriv(nxt, scratch)
    if xi <= 0 and t > 0 then -- the contact ends within this step: its last fraction
      local frac = xi0 / (xi0 - xi)
      for k = 1, 12 do y[k] = y[k] + frac * h * d2[k] end
      t = t + frac * h
      break
    end
    y, nxt, t = nxt, y, t + h
    local kt = f.kt(xi)
    local fmax = f.mu * math.abs(fn)
    if kt * math.abs(y[9]) > fmax then y[9] = (y[9] > 0 and 1 or -1) * fmax / kt end
    if fn < 0 then pulled = true end
    xi_max = math.max(xi_max, xi)
    if k % 10 == 0 then trace[#trace + 1] = {t, f.elastic(xi)} end
  end
  local r = {vn = y[5] - y[3], vt1 = y[4], vt2 = y[6], w1 = y[7], w2 = y[8], tc = t, xi_max = xi_max,
             trace = trace, jt = y[10], jn = y[11], pulled = pulled}
  r.slides = math.abs(y[10]) >= (1 - 1e-3) * f.mu * y[12]
  r.u = r.vt1 - r.vt2 + p.R1 * r.w1 + p.R2 * r.w2
  return r
end

-- Walton's rigid-body limit: normal restitution e (the measured one), Coulomb mu, contact
-- mobilities B_n = 1/m1 + 1/m2, B_t = B_n + R1^2/I1 + R2^2/I2. Gross sliding throughout when the
-- slip u0 >= mu (1 + e) vn B_t / B_n (then J_t = mu J_n, exact for any law); else the contact
-- point ends rolling (u' = 0; tangential compliance changes this regime, Maw et al. 1976).
function M.walton(p, o, e)
  local plate = p.m2 == nil
  local bn = 1 / p.m1 + (plate and 0 or 1 / p.m2)
  local bt = bn + p.R1 ^ 2 / p.I1 + (plate and 0 or p.R2 ^ 2 / p.I2)
  local vt0, w10, w20 = o.vt or 0, o.w1 or 0, o.w2 or 0
  local u0 = vt0 + p.R1 * w10 + (plate and 0 or p.R2 * w20)
  local jn = (1 + e) * o.vn / bn
  local sliding = math.abs(u0) >= o.mu * jn * bt
  local jt = sliding and -(u0 > 0 and 1 or -1) * o.mu * jn or -u0 / bt
  local r = {sliding = sliding, jt = jt, vn = e * o.vn}
  r.vt1 = vt0 + jt / p.m1
  r.vt2 = plate and 0 or -jt / p.m2
  r.w1 = w10 + p.R1 * jt / p.I1
  r.w2 = plate and 0 or w20 + p.R2 * jt / p.I2
  r.u = u0 + jt * bt
  return r
end

-- One impact in the simulator. Body 1 above the plate (b2 = nil) moving down at vn, or body 1
-- left of body 2 along x closing at vn (body 1 at vn, body 2 at rest unless o.v2n). Tangential:
-- body 1's velocity vt (x along the plate; y for pairs), spins w1, w2 with the sign that makes
-- u = vt + R1 w1 + R2 w2 the slip. dt = t_est / o.per. o.trace: record {t, overlap} each step.
function M.impact(p, law, o)
  local dt = o.t_est / o.per
  local plate = p.m2 == nil
  local L = 40 * math.max(p.R1, p.R2 or 0)
  local sim = bilayer.new{box = {L, L}, dt = dt, gravity = 0, seed = 1}
  local vmax = math.abs(o.vn) + math.abs(o.vt or 0) + math.abs(o.v2n or 0) +
                 p.R1 * math.abs(o.w1 or 0) + (p.R2 or 0) * math.abs(o.w2 or 0)
  sim:guards{speed = 10 * vmax, height = 100 * L}
  local s1 = sim:species{name = "one", mass = p.m1, radius = p.R1}
  local s2 = plate and s1 or sim:species{name = "two", mass = p.m2, radius = p.R2}
  local other = {e = 0.9, tn = 100 * dt} -- pairs not under test never touch; each needs a law
  for _, a in ipairs{s1, s2} do
    for _, b in ipairs{s1, s2, "plate"} do sim:contact(a, b, other) end
  end
  sim:contact(s1, plate and "plate" or s2, law)
  sim:plate{}
  local gap = o.gap or 0.37 * o.vn * dt -- the contact starts 0.37 of a step in
  local c, z0 = L / 2, plate and 0 or 3 * math.max(p.R1, p.R2)
  local overlap, read
  if plate then
    local q = sim:particle(sim:add(s1, {c, c, p.R1 + gap}, {o.vt or 0, 0, -o.vn}))
    q.spin = {0, -(o.w1 or 0), 0}
    overlap = function() return p.R1 - q.z end
    read = function() return {vn = q.vz, vt1 = q.vx, vt2 = 0, w1 = -q.wy, w2 = 0} end
  else
    local s = p.R1 + p.R2
    local v2n = o.v2n or 0
    local q1 = sim:particle(sim:add(s1, {c - s / 2, c, z0}, {o.vn - v2n, o.vt or 0, 0}))
    local q2 = sim:particle(sim:add(s2, {c + s / 2 + gap, c, z0}, {-v2n, 0, 0}))
    q1.spin, q2.spin = {0, 0, o.w1 or 0}, {0, 0, o.w2 or 0}
    overlap = function() return s - (q2.x - q1.x) end
    read = function()
      return {vn = q2.vx - q1.vx, vt1 = q1.vy, vt2 = q2.vy, w1 = q1.wz, w2 = q2.wz}
    end
  end
  local out = {trace = {}}
  if o.trace then
    local function crossing(t0, a, t1, b) return t0 + (t1 - t0) * a / (a - b) end
    local o_prev, t_prev, t_in, xi_max = overlap(), sim.time, nil, 0
    for _ = 1, 10 * o.per + 1000 do
      sim:run{steps = 1}
      local x = overlap()
      if not t_in and x > 0 then t_in = crossing(t_prev, o_prev, sim.time, x) end
      if t_in and x > 0 then out.trace[#out.trace + 1] = {sim.time, x} end
      xi_max = math.max(xi_max, x)
      if t_in and x <= 0 then out.tc = crossing(t_prev, o_prev, sim.time, x) - t_in break end
      o_prev, t_prev = x, sim.time
    end
    for _, row in ipairs(out.trace) do row[1] = row[1] - t_in end
    out.xi_max = xi_max
  else
    sim:run{steps = math.ceil(gap / (o.vn * dt)) + 3 * o.per}
  end
  sim:run{steps = 2}
  assert(overlap() < 0, "impact: still in contact")
  local r = read()
  for k, v in pairs(r) do out[k] = v end
  out.u = out.vt1 - out.vt2 + p.R1 * out.w1 + (plate and 0 or p.R2 * out.w2)
  out.e = out.vn / o.vn
  sim:close()
  return out
end

-- The largest |a_k - b_k| / scale over a list of pairs.
function M.worst(rows, scale)
  local w = 0
  for _, r in ipairs(rows) do w = math.max(w, math.abs(r[1] - r[2]) / scale) end
  return w
end

-- Writes rows (lists of numbers) to DIR/name.dat when write=DIR was given.
function M.save(name, header, rows)
  if M.write == "" then return end
  local f = assert(io.open(M.write .. "/" .. name .. ".dat", "w"))
  f:write("# " .. header .. "\n")
  for _, r in ipairs(rows) do
    local cells = {}
    for k, v in ipairs(r) do cells[k] = string.format("%.9g", v) end
    f:write(table.concat(cells, " "), "\n")
  end
  f:close()
end

return M
