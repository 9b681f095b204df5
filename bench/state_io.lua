-- state_io.lua: saves the settled baseline's particle state as a Lua file and loads it back,
-- so that instruction counts (valgrind, 50 times slower) are taken on a settled state.
--   bilayer scenario bench/state_io.lua mode=save file=state.lua [settle=1]
--   bilayer scenario bench/state_io.lua mode=run file=state.lua steps=2000
--   (either: [skin=5e-4] [sort_every=10] [glued=false])
local mode, file = param("mode", "save"), param("file", "state.lua")
local settle, steps = param("settle", 1), param("steps", 2000)
local glued = param("glued", false)
local sim, heavy = bilayer.baseline{skin = param("skin", 5e-4), sort_every = param("sort_every", 10)}
if mode == "save" then
  sim:run{time = settle, progress = false}
  local f = assert(io.open(file, "w"))
  f:write("return {\n")
  for i = 1, sim.n do
    local p = sim:particle(i)
    f:write(string.format("{%a,%a,%a,%a,%a,%a,%a,%a,%a},\n", p.x, p.y, p.z, p.vx, p.vy, p.vz, p.wx, p.wy, p.wz))
  end
  f:write("}\n")
  f:close()
else
  local state = dofile(file)
  for i, s in ipairs(state) do
    local p = sim:particle(i)
    p.position, p.velocity, p.spin = {s[1], s[2], s[3]}, {s[4], s[5], s[6]}, {s[7], s[8], s[9]}
  end
  if glued then heavy:glue() end
  sim:run{steps = 200, progress = false} -- the springs load again
  local t0 = bilayer.clock()
  sim:run{steps = steps, progress = false}
  local s = sim:stats()
  print(string.format("%d particles, %d steps, %.3g s: %.3g particle-steps/s, %.2f pairs/particle",
                      sim.n, steps, bilayer.clock() - t0, sim.n * steps / (bilayer.clock() - t0), s.list_pairs / sim.n))
end
