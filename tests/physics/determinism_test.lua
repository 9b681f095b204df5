-- The same scenario and seed run twice give bit-identical states; another seed does not.
local C = require "bilayer.test"

local function fingerprint(seed)
  local sim, heavy = bilayer.baseline{nx = 16, ny = 16, c = 0.4, seed = seed}
  sim:run{steps = 3000}
  local parts = {}
  local x, y, z, vx, vy, vz = sim:state()
  for i = 1, #x do
    parts[#parts + 1] = string.format("%a %a %a %a %a %a", x[i], y[i], z[i], vx[i], vy[i], vz[i])
    local w = sim:particle(i).spin
    parts[#parts + 1] = string.format("%a %a %a", w[1], w[2], w[3])
  end
  return table.concat(parts, "\n"), #x
end

local a, n = fingerprint(7)
local b = fingerprint(7)
local c = fingerprint(8)
C.check(a == b, "two runs with seed 7 (%d particles, 3000 steps): bit-identical", n)
C.check(a ~= c, "a run with seed 8 differs")
C.finish()
