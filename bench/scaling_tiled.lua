-- scaling_tiled.lua: particle-steps per second of a settled baseline k x k times as large, so
-- that every size of bench/scaling.sh is timed on the same physical state (a lattice that has
-- just been built is still falling onto the plate: few contacts, and cost per particle-step
-- then depends on how long one waits).
--   bilayer scenario bench/scaling_tiled.lua k=4 [nx=28] [settle=1] [steps=1000] [c=0.2]
--     [order=tiles|rows] [sort_every=10]
-- A baseline of nx x nx heavy particles settles for `settle` s; a baseline of k nx x k nx heavy
-- particles, with k^2 times the light ones, then takes k x k copies of that state (positions,
-- velocities, spins; contact springs start from zero), and runs `steps` steps after 200 steps
-- that let the springs build up. Prints what bench/throughput.lua prints. order=tiles numbers
-- the copies tile by tile (a particle's neighbours in the next row of tiles are k tiles of
-- indices away); order=rows numbers each species row by row of the cell grid, as a lattice is
-- built. The engine sorts the storage by cell at its first list build and every sort_every
-- rebuilds after (sort_every=0: never), so the order given matters only with sort_every=0.
local k = param("k", 4)
local nx = param("nx", 28)
local settle = param("settle", 1)
local steps = param("steps", 1000)
local c = param("c", 0.2)
local order = param("order", "tiles")
local sort_every = param("sort_every", 10)
assert(order == "tiles" or order == "rows", "order must be tiles or rows")

local small, _, small_light = bilayer.baseline{nx = nx, ny = nx, c = c}
small:run{time = settle, progress = false, checkpoint = false}
local nheavy, nlight = small.n - small_light:count(), small_light:count()
local x, y, z, vx, vy, vz = small:state()
local w = {}
for i = 1, small.n do w[i] = small:particle(i).spin end
local lx, ly = table.unpack(small.box)

local sim, _, light = bilayer.baseline{nx = k * nx, ny = k * nx, c = 0,
                                       sort_every = sort_every}
sim:scatter(light, {count = k * k * nlight})
assert(sim.n == k * k * small.n, "the tiled system has the wrong number of particles")
-- the copies, heavy ones first (the lattice's indices), then light ones (the scatter's); in tile
-- order straight from the loops (no tables: the script's own memory stays out of the peak that
-- bench/scaling.sh reports), in row order through a sort of flat arrays
local function set(i, q, px, py)
  local p = sim:particle(i)
  p.position = {px, py, z[q]}
  p.velocity = {vx[q], vy[q], vz[q]}
  p.spin = w[q]
end
if order == "tiles" then
  for a = 0, k - 1 do
    for b = 0, k - 1 do
      local tile = a * k + b
      for q = 1, small.n do
        local i = q <= nheavy and tile * nheavy + q or k * k * nheavy + tile * nlight + (q - nheavy)
        set(i, q, x[q] + a * lx, y[q] + b * ly)
      end
    end
  end
else
  local cell = 3.5e-3 -- about the list's range: rows of cells, x along each
  local i = 0
  for _, range in ipairs{{1, nheavy}, {nheavy + 1, small.n}} do
    local key, qs, xs, ys = {}, {}, {}, {}
    for a = 0, k - 1 do
      for b = 0, k - 1 do
        for q = range[1], range[2] do
          local px, py = x[q] + a * lx, y[q] + b * ly
          local m = #qs + 1
          qs[m], xs[m], ys[m], key[m] = q, px, py, m
        end
      end
    end
    table.sort(key, function(u, v)
      local ru, rv = math.floor(ys[u] / cell), math.floor(ys[v] / cell)
      if ru ~= rv then return ru < rv end
      return xs[u] < xs[v]
    end)
    for _, m in ipairs(key) do
      i = i + 1
      set(i, qs[m], xs[m], ys[m])
    end
  end
end
sim:run{steps = 200, progress = false, checkpoint = false}
local s0 = sim:stats()
local t0 = bilayer.clock()
sim:run{steps = steps, progress = false, checkpoint = false}
local wall = bilayer.clock() - t0
local s1 = sim:stats()
print(string.format("threads 1 (%d used), tiles %d x %d of a settled %d-particle baseline (%s): ",
                    sim.threads_used, k, k, small.n, order) ..
      string.format("c = %.2f: %d particles, %d steps in %.2f s: %.3g particle-steps/s; " ..
                    "%.2f list pairs per particle, %d rebuilds (every %.0f steps)",
                    c, sim.n, steps, wall, steps * sim.n / wall, s1.list_pairs / sim.n,
                    s1.rebuilds - s0.rebuilds, steps / math.max(1, s1.rebuilds - s0.rebuilds)))
