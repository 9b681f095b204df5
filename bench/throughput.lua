-- throughput.lua: particle-steps per second of the engine alone (no observer, no callback) on
-- the baseline after it has settled.
--   bilayer scenario bench/throughput.lua [c=0.2] [settle=1] [steps=100000] [glued=false] [mu=0.5]
--     [threads=1] [thread_min=1000] [skin=5e-4] [nx=50] [observers=none|velocity|collisions|power|contacts]
--     (power: the power observer every step; contacts: the contacts observer at its default)
local c = param("c", 0.2)
local settle = param("settle", 1)
local steps = param("steps", 100000)
local glued = param("glued", false)
local mu = param("mu", 0.5)
local threads = param("threads", 1)
local thread_min = param("thread_min", 1000) -- mobile particles per thread, else one thread
local skin = param("skin", 5e-4)
local nx = param("nx", 50)
local observers = param("observers", "none") -- none, velocity (one per species), collisions, ...
local sim, heavy = bilayer.baseline{c = c, mu = mu, threads = threads, thread_min = thread_min,
                                     skin = skin, nx = nx, ny = nx}
if glued then heavy:glue() end
local light = sim:get_species("light")
if observers == "velocity" then
  sim:observe("velocity", {species = heavy}); sim:observe("velocity", {species = light})
elseif observers == "collisions" then
  sim:observe("collisions", {species = light})
elseif observers == "power" then
  sim:observe("power", {every = 1})
elseif observers == "contacts" then
  sim:observe("contacts", {})
end
sim:run{time = settle, progress = false}
local s0 = sim:stats()
local t0 = bilayer.clock()
sim:run{steps = steps, progress = false}
local wall = bilayer.clock() - t0
local s1 = sim:stats()
print(string.format("threads %d (%d used), skin %.2g mm: ", threads, sim.threads_used, skin * 1e3) .. string.format("c = %.2f%s, mu = %.2f: %d particles, %d steps in %.2f s: %.3g particle-steps/s; " ..
                    "%.2f list pairs per particle, %d rebuilds (every %.0f steps)",
                    c, glued and " (heavy glued)" or "", mu, sim.n, steps, wall, steps * sim.n / wall,
                    s1.list_pairs / sim.n, s1.rebuilds - s0.rebuilds,
                    steps / math.max(1, s1.rebuilds - s0.rebuilds)))
