-- paper/point.lua: one point of the paper's sweeps: the baseline with any of its parameters
-- changed, a transient, then velocity observers on both layers (and, with full=true, every
-- observer of claims 8-10 and the camera-frame velocities). Leaves its numbers in summary=
-- (a Lua table file) for the sweep that started it, and its results in output= (HDF5).
--   bilayer scenario paper/point.lua [c=0.2] [gamma=2] [f=50] [mu=0.5] [e=0.7] [e_hh=0.5]
--     [mass_ratio=0.2476] [glued=false] [nx=50] [ny=50] [time=8] [transient=2] [seed=1]
--     [full=false] [threads=1] [output=point.h5] [summary=none] [frames=1]
local P = bilayer.paper
local c = param("coverage", P.coverage)
local gamma = param("gamma", P.gamma)
local f = param("frequency", P.frequency)
local mu = param("mu", P.mu)
local e = param("e_n", P.e_n)
local e_hh = param("e_hh", P.e_hh)
local mass_ratio = param("mass_ratio", P.light_mass / P.heavy_mass)
local glued = param("glued", false)
local nx, ny = param("nx", P.nx), param("ny", P.ny)
local time = param("time", 8)            -- simulated seconds, transient included
local transient = param("transient", 2)  -- not measured (docs/model.md)
local seed = param("seed", 1)
local full = param("full", false)
local threads = param("threads", 1)
local summary = param("summary", "none")
local frames = param("frames", 1)        -- seconds between particle frames in the output

local t0 = bilayer.clock()
local sim, heavy, light = bilayer.baseline{coverage = c, gamma = gamma, frequency = f, mu = mu, e_n = e,
                                           e_hh = e_hh, mass_ratio = mass_ratio, nx = nx, ny = ny,
                                           seed = seed, threads = threads}
if glued then heavy:glue() end
print(string.format("point: %d heavy%s + %d light (c = %.2f, M/m = %.4g), Gamma = %g, f = %g Hz, " ..
                    "mu = %g, e = %g, e_hh = %g, seed %d, %g s (%g s transient)", heavy:count(),
                    glued and " (glued)" or "", light:count(), c, mass_ratio, gamma, f, mu, e, e_hh,
                    seed, time, transient))
bilayer.default_output(sim, "point", frames)

local start = transient
local obs = {light = sim:observe("velocity", {species = light, start = start}),
             heavy = sim:observe("velocity", {species = heavy, start = start})}
if full then
  -- the transient check: T_g of the light layer from t = 0
  obs.light_from_zero = sim:observe("velocity", {species = light, interval = 0.01})
  -- the experiment's camera: displacement over a 1/60 s frame, sampled every 0.1013 s
  obs.camera = sim:observe("velocity", {species = light, start = start, frame = 1 / 60,
                                        interval = 0.1013})
  obs.camera_heavy = sim:observe("velocity", {species = heavy, start = start, frame = 1 / 60,
                                              interval = 0.1013})
  obs.collisions = sim:observe("collisions", {species = light, start = start})
  obs.first_collision = sim:observe("first_collision", {species = light, partner = heavy,
                                                        start = start})
  obs.correlation = sim:observe("correlation", {species = light, start = start, interval = 0.0113})
  obs.trajectory = sim:observe("trajectory", {particles = {heavy:count() + 1},
                                              start = time - 0.25})
end
sim:run{time = time}
-- a point that measured nothing fails (its sweep says so) rather than leaving F = nan
bilayer.check_measured("paper/point.lua", light, obs.light:result(), time - transient, 1.3e-3)
if not glued then -- a glued layer never moves horizontally
  bilayer.check_measured("paper/point.lua", heavy, obs.heavy:result(), time - transient, 1.3e-3)
end

-- numbers and the arrays the figures need; no event logs (they stay in the HDF5 file)
local keep = {x_h = 1, p_h = 1, gauss_h = 1, x_z = 1, p_z = 1, gauss_z = 1, time = 1,
              temperature = 1, count = 1, rate = 1, between_count = 1, between_n = 1,
              z_same_h = 1, p_same_h = 1, z_other_h = 1, p_other_h = 1, z_same_3d = 1,
              p_same_3d = 1, z_other_3d = 1, p_other_3d = 1, r = 1, C_par = 1, C_par_err = 1,
              C_perp = 1, C_perp_err = 1, pairs = 1, x = 1, y = 1, mark_x = 1, mark_y = 1,
              mark_partner = 1}
local out = {parameters = {c = c, gamma = gamma, f = f, mu = mu, e_n = e, e_hh = e_hh,
                           mass_ratio = mass_ratio, glued = glued, nx = nx, ny = ny, time = time,
                           transient = transient, seed = seed},
             heavy_count = heavy:count(), light_count = light:count(), n = sim.n,
             wall = bilayer.clock() - t0, steps = sim.step}
for name, o in pairs(obs) do
  local r, s = o:result(), {}
  local wanted = name == "light_from_zero" and {time = 1, temperature = 1} or keep
  for k, v in pairs(r) do
    if type(v) ~= "table" or wanted[k] then s[k] = v end
  end
  out[name] = s
end
out.light.height = bilayer.mean_height(sim, light)
out.heavy.height = bilayer.mean_height(sim, heavy)
for _, name in ipairs{"light", "heavy"} do
  local r = out[name]
  print(string.format("  %-6s F = %.3f +- %.3f (vx, vy; %d sample times), F_z = %.2f +- %.2f, " ..
                      "T_g = %.4g +- %.2g J", name, r.F_h, r.F_h_err, r.samples, r.F_z, r.F_z_err,
                      r.temperature_mean, r.temperature_err))
end
print(string.format("  %.3g s simulated in %.0f s of wall time", time, out.wall))
bilayer.summary(out) -- for bilayer.sweep (the file BILAYER_SUMMARY names)
if summary ~= "none" then bilayer.save_table(summary, out) end
