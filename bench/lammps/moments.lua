-- moments.lua: the light layer's F and T_g from LAMMPS's moments file (columns: step,
-- <(vx^2+vy^2)/2>, <(vx^4+vy^4)/2> over the light particles), with a 16-block error.
--   bilayer scenario bench/lammps/moments.lua file=moments.txt [skip=0]
local file = param("file", "moments.txt")
local skip = param("skip", 0) -- samples to drop at the start
local m2, m4 = {}, {}
for line in io.lines(file) do
  local s, a, b = line:match("^%s*(%d+)%s+(%S+)%s+(%S+)")
  if s then m2[#m2 + 1], m4[#m4 + 1] = tonumber(a), tonumber(b) end
end
local function flatness(lo, hi)
  local a, b = 0, 0
  for k = lo, hi do a, b = a + m2[k], b + m4[k] end
  local n = hi - lo + 1
  return (b / n) / (a / n) ^ 2, a / n
end
local n = #m2 - skip
local F, v2 = flatness(skip + 1, #m2)
local blocks, len, fb, tb = 16, n // 16, {}, {}
for b = 1, blocks do
  local f, t = flatness(skip + (b - 1) * len + 1, skip + b * len)
  fb[b], tb[b] = f, bilayer.paper.light_mass * t
end
local function stderr(x)
  local mean, var = 0, 0
  for b = 1, blocks do mean = mean + x[b] / blocks end
  for b = 1, blocks do var = var + (x[b] - mean) ^ 2 / (blocks - 1) end
  return math.sqrt(var / blocks)
end
print(string.format("LAMMPS  light layer: F = %.4f +- %.4f, T_g = %.5g +- %.2g J (%d samples)", F,
                    stderr(fb), bilayer.paper.light_mass * v2, stderr(tb), n))
print(string.format("AGREE lammps %.6g %.6g %.6g %.6g", F, stderr(fb), bilayer.paper.light_mass * v2, stderr(tb)))
