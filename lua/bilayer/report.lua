-- report.lua: the measurement loop the layer scenarios share: a transient, then horizontal
-- velocity moments of every species sampled at an interval incommensurate with the plate.
local bilayer = ...

local function clock() return os.clock() end

--- Runs `time` seconds (the first `transient` unmeasured) and prints, per species, the
--- flatness F of vx, vy pooled, the granular temperature and the mean height.
function bilayer.measure_layers(sim, species, o)
  local time, transient, interval = o.time, o.transient, o.interval or 1.3e-3
  if transient >= time then transient = time / 2 end
  local t0 = clock()
  local steps0 = sim.step
  sim:run{time = transient}
  local acc = {}
  for k, s in ipairs(species) do acc[k] = {bilayer.horizontal_moments(s)} end
  sim:run{time = time - transient, interval = interval, callback = function()
    for _, a in ipairs(acc) do a[1](sim) end
  end}
  local wall = clock() - t0
  local out = {}
  for k, s in ipairs(species) do
    local r = acc[k][2]()
    r.height = bilayer.mean_height(sim, s)
    out[s.name] = r
    print(string.format("  %-6s %5d particles: F = %.3f (vx, vy pooled, %d values), " ..
                        "T_g = %.4g J, mean height %.3f mm", s.name, s:count(), r.flatness, r.n,
                        r.temperature, r.height * 1e3))
  end
  local ps = (sim.step - steps0) * sim.n / wall
  print(string.format("  %.3g s simulated in %.1f s of CPU: %.3g particle-steps/s (all %d " ..
                      "particles, sampling included)", time, wall, ps, sim.n))
  out.particle_steps_per_second = ps
  return out
end
