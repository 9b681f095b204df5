-- Nine identical oblique collisions with friction side by side in one simulation end exactly as
-- the same collision alone (to round-off): the pair loop's candidate test runs over the whole
-- list at once (in blocks, where a lone pair takes its scalar tail), and a pair it drops or
-- keeps by mistake shows here. (A variant of that test once dropped pairs whose spring was
-- slipping when they parted (here: mu = 0.1 and a fast spin): their release went uncorrected and their touch flag stayed set,
-- an O(dt) error no binary-collision test could see.)
local C = require "bilayer.test"
local collide = require "collide"
local tn, R = 1e-3, bilayer.paper.radius

-- returns, per pair, the first sphere's velocity and spin and the second's, after the impact
local function run(npairs)
  local sim = collide.scene("heavy", "light", {e = 0.7, tn = tn, mu = 0.1, kt_kn = 2 / 7}, tn / 100)
  local pairs = {}
  for k = 0, npairs - 1 do
    local x, y = 0.004 + 0.005 * (k % 3), 0.008 + 0.014 * (k // 3)
    local a = sim:add("heavy", {x, y, 0.01}, {0.5, 0.1, -0.05})
    local b = sim:add("light", {x + 2 * R * 0.8 + 2e-5, y, 0.01 + 2 * R * 0.6}, {-0.2, 0, 0})
    sim:particle(a).spin = {0, 400, 0}
    pairs[#pairs + 1] = {a, b}
  end
  sim:run{steps = 1}
  local listed = sim:stats().list_pairs
  sim:run{steps = 399}
  local out = {}
  for _, ab in ipairs(pairs) do
    local pa, pb = sim:particle(ab[1]), sim:particle(ab[2])
    out[#out + 1] = {pa.velocity, pa.spin, pb.velocity, pb.spin}
  end
  return out, listed
end

local alone = run(1)[1]
local many, listed = run(9)
C.check(listed >= 9, "the nine pairs are in the list together (%g entries)", listed)
local worst, scale = 0, 0
for _, r in ipairs(many) do
  for q = 1, 4 do
    for c = 1, 3 do
      worst = math.max(worst, math.abs(r[q][c] - alone[q][c]))
      scale = math.max(scale, math.abs(alone[q][c]))
    end
  end
end
C.check(math.abs(alone[1][1] - 0.5) > 1e-3, "the spheres collided (vx %.4f m/s)", alone[1][1])
C.check(worst <= 1e-9 * scale, "nine pairs at once against one alone: largest difference %.2e " ..
        "(velocities and spins up to %.3g)", worst, scale)
C.finish()
