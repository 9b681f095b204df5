-- The threaded force loop and integrator give the physics of the single-threaded ones: two
-- threads are deterministic (bit-identical run to run) and agree with one thread to round-off
-- (the forces are summed in another order, so the last bits differ and then grow slowly). A
-- run whose threads would get fewer than thread_min mobile particles each takes one thread:
-- then two threads give one thread's bits.
local C = require "bilayer.test"

local function state(threads, steps, o)
  o = o or {}
  local sim, heavy = bilayer.baseline{nx = 24, ny = 24, c = 0.4, threads = threads,
                                      thread_min = o.thread_min or 0}
  if o.glued then heavy:glue() end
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
local two, sim2 = state(2, 3000)
local again = state(2, 3000)
C.check(bilayer.new{dt = 1e-5}.threads == 1, "the default is one thread")
C.check(sim2.threads_used == 2 and sim.threads_used == 1, "thread_min = 0: the run takes both threads")
C.check(largest_difference(two, again, 1, 6) == 0, "two threads, run twice: bit-identical states")
local d, dv = largest_difference(one, two), largest_difference(one, two, 4, 6)
C.check(d < 1e-12 and dv < 1e-9, "one against two threads after 3000 steps: positions differ by " ..
        "%.2e m, velocities by %.2e m/s (round-off)", d, dv)

-- the glued scene's ~200 mobile light particles: below the default thread_min of 1000 a thread
local glued1 = state(1, 500, {glued = true, thread_min = 1000})
local glued2, g2 = state(2, 500, {glued = true, thread_min = 1000})
C.check(bilayer.new{dt = 1e-5}.thread_min == 1000, "the default thread_min is 1000")
C.check(g2.threads == 2 and g2.threads_used == 1, "few mobile particles: one thread used (%d)",
        g2.threads_used)
C.check(largest_difference(glued1, glued2, 1, 6) == 0,
        "two threads below thread_min give one thread's bits")
local _, g0 = state(2, 1, {glued = true, thread_min = 0})
C.check(g0.threads_used == 2, "thread_min = 0: every thread, however few the particles")
C.check(not pcall(bilayer.new, {dt = 1e-5, thread_min = -1}), "thread_min < 0 is refused")
C.finish()
