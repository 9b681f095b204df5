-- paper/glue_point.lua: one point of paper/glued_grid.lua (claim 4): the heavy layer glued to
-- the plate either as the perfect lattice it starts from (config=lattice: glued at t = 0) or as
-- a snapshot of the settled free layer (config=snapshot: the free bilayer runs `transient` s,
-- the light layer's F is measured over `free` s, then the heavy spheres are glued where they
-- are). Either way the glued system runs `settle` s unmeasured, then F and T_g of the light
-- layer are measured over `glued` s. Leaves summary= for its sweep.
--   bilayer scenario paper/glue_point.lua [config=lattice] [mu=0.5] [seed=1] [transient=0.5]
--     [free=2] [settle=0.3] [glued=3] [output=glue.h5] [summary=none]
local config = param("config", "lattice")
local mu = param("mu", bilayer.paper.mu)
local seed = param("seed", 1)
local transient = param("transient", 0.5)
local free = param("free", 2)
local settle = param("settle", 0.3)
local glued = param("glued", 3)
local summary = param("summary", "none")
if config ~= "lattice" and config ~= "snapshot" then
  bilayer.raise("paper/glue_point.lua: config must be lattice or snapshot (got '" .. tostring(config) .. "')")
end

local t0 = bilayer.clock()
local sim, heavy, light = bilayer.baseline{mu = mu, seed = seed}
bilayer.default_output(sim, "glue", 1)
local out = {parameters = {config = config, mu = mu, seed = seed, transient = transient,
                           free = free, settle = settle, glued = glued}}
local function measure(time)
  local v = sim:observe("velocity", {species = light, start = sim.time})
  sim:run{time = time}
  local r = v:result()
  return {F = r.F_h, F_err = r.F_h_err, T = r.temperature_mean, T_err = r.temperature_err,
          samples = r.samples}
end
if config == "snapshot" then
  sim:run{time = transient}
  out.free = measure(free)
end
-- the heavy layer as it is now: its centres' spread in height says how far from a lattice it is
local _, _, z = sim:state(heavy)
local zmean, zvar = 0, 0
for i = 1, #z do zmean = zmean + z[i] / #z end
for i = 1, #z do zvar = zvar + (z[i] - zmean)^2 / #z end
out.heavy_height_spread = math.sqrt(zvar)
heavy:glue()
sim:run{time = settle}
out.glued = measure(glued)
out.wall = bilayer.clock() - t0
print(string.format("glue_point: %s, mu = %g, seed %d: glued F = %.3f +- %.3f%s (heavy height " ..
                    "spread %.3g m; %.0f s of wall time)", config, mu, seed, out.glued.F, out.glued.F_err,
                    out.free and string.format(", free F = %.3f +- %.3f", out.free.F, out.free.F_err) or "",
                    out.heavy_height_spread, out.wall))
bilayer.summary(out) -- for bilayer.sweep (the file BILAYER_SUMMARY names)
if summary ~= "none" then bilayer.save_table(summary, out) end
