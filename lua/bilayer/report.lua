-- SPDX-License-Identifier: GPL-3.0-or-later
-- report.lua: the measurement loop the layer scenarios share: a transient, then horizontal
-- velocity moments of every species sampled at an interval incommensurate with the plate.
local bilayer = ...

local function clock() return bilayer.clock() end

--- The output file a shipped scenario writes: param output= (default NAME.h5 in the current
--- folder, "none" for no file) and overwrite= (default false: an existing file is an error).
--- The command line is checked first (bilayer.check_params), so that a typo leaves no file.
function bilayer.default_output(sim, name, interval)
  local file = bilayer.param("output", name .. ".h5")
  local overwrite = bilayer.param("overwrite", false)
  bilayer.check_params()
  if file == "none" then return file end
  local ok, err = pcall(sim.output, sim, {file = file, overwrite = overwrite,
                                          interval = interval or 0.05})
  if not ok then -- the engine's message, said in this scenario's parameters where it helps
    local exists = type(err) == "string" and err:match("output: '(.-)' exists;")
    bilayer.raise(exists and string.format("output: '%s' exists; remove it, choose another " ..
                                           "output=, or rerun with overwrite=true", exists)
                  or tostring(err))
  end
  return file
end

--- bilayer.check_measured(fn, s, r, span, interval): r, the velocity result of species s over
--- `span` seconds sampled every `interval`; an error naming fn when it measured nothing (no
--- F = nan printed), a line on stderr when the observer dropped sample times (it starts at
--- the layer's first motion).
function bilayer.check_measured(fn, s, r, span, interval)
  local expected = math.floor(span / interval + 1e-9)
  if r.samples == 0 or r.F_h ~= r.F_h then
    bilayer.raise(string.format("%s: nothing measured for '%s': %d samples " ..
      "with horizontal motion in the %g s after the transient (about %d sample times; the " ..
      "velocity observer skips those that find the layer at rest): run longer", fn, s.name,
      math.tointeger(r.samples) or r.samples, span, expected))
  end
  if r.samples < expected - 1 then
    io.stderr:write(string.format("%s: '%s': %d of about %d sample times " ..
      "dropped (the layer was still at rest: the velocity observer starts at its first motion)\n",
      fn, s.name, expected - math.tointeger(r.samples), expected))
  end
  return r
end

local measure_options = {time = "positive", transient = "nonnegative", interval = "positive"}

--- Runs `time` seconds (the first `transient` unmeasured, default 0; a transient not shorter
--- than time becomes time/2, said on stderr) with a velocity observer on each species, and
--- prints F of vx, vy pooled (block-averaged error), T_g and the mean height. A species that
--- was never sampled moving is an error: nothing is printed as F = nan.
function bilayer.measure_layers(sim, species, o)
  o = bilayer.check_options("bilayer.measure_layers", o, measure_options, {"time"})
  if type(species) ~= "table" or #species == 0 then
    bilayer.raise("bilayer.measure_layers: species must be a list of species (got " ..
                  type(species) .. ")")
  end
  local time, transient, interval = o.time, o.transient or 0, o.interval or 1.3e-3
  if transient >= time then
    io.stderr:write(string.format("bilayer.measure_layers: transient = %g s is not shorter than " ..
      "time = %g s: the first %g s are dropped instead\n", transient, time, time / 2))
    transient = time / 2
  end
  local t0 = clock()
  local obs = {}
  for k, s in ipairs(species) do
    obs[k] = bilayer.protect(sim.observe, sim, "velocity",
                             {species = s, interval = interval, start = sim.time + transient})
  end
  local _, ran = bilayer.protect(sim.run, sim, {time = time}) -- ran: integrated here, not skipped by a resume
  local wall = clock() - t0
  local out, results = {}, {}
  for k, s in ipairs(species) do 
    results[k] = bilayer.check_measured("bilayer.measure_layers", s, obs[k]:result(),
                                        time - transient, interval)
  end
  for k, s in ipairs(species) do
    local r = results[k]
    r.height = bilayer.mean_height(sim, s)
    out[s.name] = r
    bilayer.summary{[s.name] = r} -- what a sweep's task leaves for the sweep to collect
    local err = r.F_h_err == r.F_h_err and string.format("%.3f", r.F_h_err)
                or "? (too few samples for a block error)"
    print(string.format("  %-6s %5d particles: F = %.3f +- %s (vx, vy pooled; %d samples), " ..
                        "F_z = %.2f, T_g = %.4g J, mean height %.3f mm", s.name, s:count(),
                        r.F_h, err, r.samples, r.F_z, r.temperature_mean, r.height * 1e3))
  end
  local ps = ran > 0 and ran * sim.n / wall or 0 -- a resume at the run's end integrates nothing
  print(string.format("  %.3g s simulated in %.1f s of wall time: %.3g particle-steps/s (all %d " ..
                      "particles, observers included%s)", ran * sim.dt, wall, ps, sim.n,
                      ran * sim.dt < time - 1e-12 and string.format("; resumed, %.3g s of the " ..
                      "%.3g s run here", ran * sim.dt, time) or ""))
  out.particle_steps_per_second = ps
  return out
end
