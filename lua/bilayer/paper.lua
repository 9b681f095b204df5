-- SPDX-License-Identifier: GPL-3.0-or-later
-- paper.lua: the baseline system of Burdeau & Viot (docs/model.md) as one function,
-- and small helpers that scenarios share.
local bilayer = ...

bilayer.paper = {
  radius = 1.5e-3,          -- m, both species
  heavy_mass = 92.5e-6,     -- kg
  light_mass = 22.9e-6,     -- kg
  nx = 50, ny = 50,         -- heavy triangular lattice
  packing = 0.9,            -- 2D packing fraction of the heavy layer
  gamma = 2, frequency = 50,
  tn = 1e-3,                -- s, every collision type
  dt = 1e-5,                -- s = tn / 100
  e_hh = 0.5, e_n = 0.7,    -- restitution: heavy-heavy, and every other type
  mu = 0.5, kt_kn = 2 / 7,
  coverage = 0.2,
}

local baseline_options = {coverage = "nonnegative", gamma = "nonnegative",
                          frequency = "positive", mu = "nonnegative", e_n = "restitution",
                          e_hh = "restitution", mass_ratio = "positive", nx = "count",
                          ny = "count", dt = "positive", t_n = "positive", seed = "seed",
                          clamp = "boolean", threads = "count", thread_min = "natural",
                          sort_every = "natural", skin = "nonnegative"}

local function baseline(o)
  local P = bilayer.paper
  local sim = bilayer.new{dt = o.dt or P.dt, seed = o.seed or 1, gravity = 9.81,
                          threads = o.threads, thread_min = o.thread_min,
                          sort_every = o.sort_every, skin = o.skin}
  local heavy = sim:species{name = "heavy", mass = P.heavy_mass, radius = P.radius}
  local light_mass = o.mass_ratio and o.mass_ratio * P.heavy_mass or P.light_mass
  local light = sim:species{name = "light", mass = light_mass, radius = P.radius}
  local law = function(e)
    return {e = e, tn = o.t_n or P.tn, mu = o.mu or P.mu, kt_kn = P.kt_kn, clamp = o.clamp}
  end
  sim:contact(heavy, heavy, law(o.e_hh or P.e_hh))
  for _, pair in ipairs{{heavy, light}, {light, light}, {heavy, "plate"}, {light, "plate"}} do
    sim:contact(pair[1], pair[2], law(o.e_n or P.e_n))
  end
  local plate = sim:plate{gamma = o.gamma or P.gamma, frequency = o.frequency or P.frequency}
  sim:lattice(heavy, {nx = o.nx or P.nx, ny = o.ny or P.ny, packing = P.packing})
  sim:scatter(light, {coverage = o.coverage or P.coverage})
  return sim, heavy, light, plate
end

--- sim, heavy, light, plate = bilayer.baseline{coverage=, gamma=, frequency=, mu=, e_n=, e_hh=,
---   mass_ratio=, nx=, ny=, dt=, t_n=, seed=, clamp=, threads=, thread_min=, sort_every=, skin=}: the paper's baseline
---   with overrides (each checked; an engine error names the caller's line). The short names
---   c, f, e, tn, e_heavy_heavy are aliases (bilayer.aliases).
function bilayer.baseline(o)
  o = bilayer.canonical_options("bilayer.baseline", o)
  return bilayer.protect(baseline, bilayer.check_options("bilayer.baseline", o, baseline_options))
end

--- Mean height of a species' centres.
function bilayer.mean_height(sim, species)
  local _, _, z = sim:state(species)
  local sum = 0
  for i = 1, #z do sum = sum + z[i] end
  return #z > 0 and sum / #z or 0
end
