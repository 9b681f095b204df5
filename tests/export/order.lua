-- order.lua: species made in non-alphabetical order ("zinc" before "argon"), their particles
-- interleaved, each with its own velocity and spin; writes order.h5 (a frame at step 0: the
-- initial state) and expected.txt, the ATOMS lines the dump's first frame must hold: id = the
-- particle's Lua index, type = the species' index in creation order, element = its name. The
-- particles are added from the top of the box down, so that the storage sorted by cell (at the
-- run's first list build, before the first frame) holds them in the reverse order: the file
-- must list them by index all the same.
local sim = bilayer.new{box = {0.02, 0.02}, dt = 1e-5, gravity = 9.81, seed = 1}
local zinc = sim:species{name = "zinc", mass = 9.25e-5, radius = 1.5e-3}
local argon = sim:species{name = "argon", mass = 2.3e-5, radius = 1e-3}
for _, pair in ipairs{{zinc, zinc}, {zinc, argon}, {argon, argon}, {zinc, "plate"},
                      {argon, "plate"}} do
  sim:contact(pair[1], pair[2], {e = 0.9, tn = 2e-4})
end
sim:plate{gamma = 0, frequency = 50}
local kinds = {zinc, argon, argon, zinc, argon}
local out = assert(io.open("expected.txt", "w"))
for i, s in ipairs(kinds) do
  local r = s == zinc and 1.5e-3 or 1e-3
  sim:add(s, {0.003 * i, 0.019 - 0.0035 * i, 0.004 + 0.003 * i}, {0.1 * i, -0.05 * i, 0.02 * i})
  local p = sim:particle(i)
  p.spin = {i, -2 * i, 3 * i}
  out:write(string.format("%d %d %s %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n",
    i, s == zinc and 1 or 2, s == zinc and "zinc" or "argon", p.x, p.y, p.z, p.vx, p.vy, p.vz,
    p.wx, p.wy, p.wz, r, s == zinc and 9.25e-5 or 2.3e-5))
end
out:close()
sim:output{file = "order.h5", interval = 1e-4, overwrite = true}
sim:run{steps = 20}
assert(sim:stats().sorts > 0, "the storage was not sorted")
