-- A run checkpointed at step k and restored continues bit-identically to the uninterrupted run,
-- with a Gamma ramp in progress, friction springs and glued particles.
local C = require "bilayer.test"
local path = os.tmpname() .. ".ck.h5"

local function fingerprint(sim)
  local parts = {}
  for i = 1, sim.n do
    local p = sim:particle(i)
    parts[#parts + 1] = string.format("%a %a %a %a %a %a %a %a %a", p.x, p.y, p.z, p.vx, p.vy,
                                      p.vz, p.wx, p.wy, p.wz)
  end
  return table.concat(parts, "\n")
end

local function scene()
  local sim, heavy, light, plate = bilayer.baseline{nx = 16, ny = 16, c = 0.4}
  sim:run{steps = 1500}
  plate:ramp{gamma = 2.6, time = 0.05} -- ramping through the checkpoint
  sim:particle(3).glued = true
  sim:run{steps = 1500}
  return sim, plate
end

local a, pa = scene()
a:checkpoint(path)
a:run{steps = 2500}
local b = bilayer.restore(path)
C.check(b.step == 3000 and b.n == a.n, "restored at step %d with %d particles", b.step, b.n)
b:run{steps = 2500}
C.check(fingerprint(a) == fingerprint(b), "2500 steps after the checkpoint: bit-identical " ..
        "positions, velocities and spins (%d particles, Gamma now %.3f)", a.n, pa.gamma_now)
C.check(a:particle(3).glued and b:particle(3).glued, "the glued particle is still glued")
-- sim:restore loads the state, observers included, into a simulation built the same way
local c, pc = scene()
local vc = c:observe("velocity", {species = "light", interval = 1e-4})
c:checkpoint(path)
c:run{steps = 2500}
local d = scene()
local vd = d:observe("velocity", {species = "light", interval = 1e-4})
d:run{steps = 700} -- elsewhere in its own history: restore replaces it
d:restore(path)
d:run{steps = 2500}
C.check(fingerprint(c) == fingerprint(d) and vc:result().F_h == vd:result().F_h and
        #vc:result().time == #vd:result().time, "sim:restore: bit-identical state and observer " ..
        "(%d samples, F = %.4f) 2500 steps on", #vd:result().time, vd:result().F_h)
local e = bilayer.baseline{nx = 10, ny = 10}
local ok, err = pcall(e.restore, e, path)
C.check(not ok and err:find("different number of particles"), "restore into another scene: %s", err)
os.remove(path)
ok, err = pcall(bilayer.restore, "/nonexistent.h5")
C.check(not ok and err:find("cannot open checkpoint"), "a missing checkpoint: %s", err)
C.finish()
