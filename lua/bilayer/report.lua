-- report.lua: the measurement loop the layer scenarios share: a transient, then horizontal
-- velocity moments of every species sampled at an interval incommensurate with the plate.
local bilayer = ...

local function clock() return bilayer.clock() end

--- The output file a shipped scenario writes: param output= (default NAME.h5 in the current
--- folder, "none" for no file) and overwrite= (default false: an existing file is an error).
function bilayer.default_output(sim, name, interval)
  local file = bilayer.param("output", name .. ".h5")
  local overwrite = bilayer.param("overwrite", false)
  if file ~= "none" then
    sim:output{file = file, overwrite = overwrite, interval = interval or 0.05}
  end
  return file
end

--- Runs `time` seconds (the first `transient` unmeasured) with a velocity observer on each
--- species, and prints F of vx, vy pooled (block-averaged error), T_g and the mean height.
function bilayer.measure_layers(sim, species, o)
  local time, transient, interval = o.time, o.transient, o.interval or 1.3e-3
  if transient >= time then transient = time / 2 end
  local t0 = clock()
  local steps0 = sim.step
  local obs = {}
  for k, s in ipairs(species) do
    obs[k] = sim:observe("velocity", {species = s, interval = interval, start = sim.time + transient})
  end
  sim:run{time = time}
  local wall = clock() - t0
  local out = {}
  for k, s in ipairs(species) do
    local r = obs[k]:result()
    r.height = bilayer.mean_height(sim, s)
    out[s.name] = r
    print(string.format("  %-6s %5d particles: F = %.3f +- %.3f (vx, vy pooled; %d samples), " ..
                        "F_z = %.2f, T_g = %.4g J, mean height %.3f mm", s.name, s:count(),
                        r.F_h, r.F_h_err, r.samples, r.F_z, r.temperature_mean, r.height * 1e3))
  end
  local ps = (sim.step - steps0) * sim.n / wall
  print(string.format("  %.3g s simulated in %.1f s of wall time: %.3g particle-steps/s (all %d " ..
                      "particles, observers included)", time, wall, ps, sim.n))
  out.particle_steps_per_second = ps
  return out
end
