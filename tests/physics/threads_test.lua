-- The threaded force loop and integrator give the physics of the single-threaded ones: two
-- threads are deterministic (bit-identical run to run) and agree with one thread to round-off
-- (the forces are summed in another order, so the last bits differ and then grow slowly).
local C = require "bilayer.test"

local function state(threads, steps)
  local sim = bilayer.baseline{nx = 24, ny = 24, c = 0.4, threads = threads}
  sim:run{steps = steps}
  local x, y, z, vx, vy, vz = sim:state()
  return {x, y, z, vx, vy, vz}, sim
end

local function largest_difference(a, b, c0, c1)
  local worst = 0
  for c = c0 or 1, c1 or 3 do
    for i = 1, #a[c] do worst = math.max(worst, math.abs(a[c][i] - b[c][i])) end
  end
  return worst
end

local one, sim = state(1, 3000)
local two = state(2, 3000)
local again = state(2, 3000)
C.check(bilayer.new{dt = 1e-5}.threads == 1, "the default is one thread")
C.check(largest_difference(two, again, 1, 6) == 0, "two threads, run twice: bit-identical states")
local d, dv = largest_difference(one, two), largest_difference(one, two, 4, 6)
C.check(d < 1e-12 and dv < 1e-9, "one against two threads after 3000 steps: positions differ by " ..
        "%.2e m, velocities by %.2e m/s (round-off)", d, dv)
C.finish()
