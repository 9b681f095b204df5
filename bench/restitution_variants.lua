-- SPDX-License-Identifier: GPL-3.0-or-later
-- restitution_variants.lua: the normal restitution and contact duration of head-on binary
-- collisions against dt for the linear law's two variants: the stated coefficients
-- (match_dt = false) and the kernel's coefficients matched to dt (match_dt = true, the
-- default; docs/accuracy.md). Each error is the worst of ten phases of the contact start
-- within a step. Prints one table row per dt and variant.
--   bilayer scenario bench/restitution_variants.lua [divs=20.37,50.37,100,100.37,200.37]
local here = (arg and arg[0] or ""):match("^(.*)/[^/]*$") or "."
package.path = here .. "/../tests/lib/?.lua;" .. here .. "/../tests/physics/?.lua;" .. package.path
local collide = require "collide"
local divs = {}
for d in param("divs", "20.37,50.37,100,100.37,200.37"):gmatch("[^,]+") do divs[#divs + 1] = tonumber(d) end
local tn, R, v = 1e-3, bilayer.paper.radius, 0.5

-- worst relative errors of e and t_c over ten phases, a on b (b may be the plate)
local function worst(a, b, e, dt, match)
  local we, wt = 0, 0
  for k = 0, 9 do
    local sim = collide.scene(a, b, {e = e, tn = tn, mu = 0.5, match_dt = match}, dt)
    local gap = (20 + k / 10) * v * dt
    local overlap, vrel
    if b == "plate" then
      local p = sim:particle(sim:add(a, {0.025, 0.025, R + gap}, {0, 0, -v}))
      overlap, vrel = function() return R - p.z end, function() return -p.vz end
    else
      local p = sim:particle(sim:add(a, {0.02, 0.025, 0.01}, {v / 2, 0, 0}))
      local q = sim:particle(sim:add(b, {0.02 + 2 * R + gap, 0.025, 0.01}, {-v / 2, 0, 0}))
      overlap, vrel = function() return 2 * R - (q.x - p.x) end, function() return p.vx - q.vx end
    end
    local t_in, t_out = collide.through(sim, overlap, 100000)
    we = math.max(we, math.abs(-vrel() / v - e) / e)
    wt = math.max(wt, math.abs((t_out - t_in) - tn) / tn)
  end
  return we, wt
end

print("| t_n / dt | variant | e_n error hh (0.5) | e_n error hl (0.7) | e_n error light-plate (0.7) | t_c error hh |")
print("| --- | --- | --- | --- | --- | --- |")
for _, div in ipairs(divs) do
  for _, match in ipairs{false, true} do
    local ehh, thh = worst("heavy", "heavy", 0.5, tn / div, match)
    local ehl = worst("heavy", "light", 0.7, tn / div, match)
    local elp = worst("light", "plate", 0.7, tn / div, match)
    print(string.format("| %g | %s | %.2e | %.2e | %.2e | %.2e |", div,
                        match and "matched (default)" or "stated", ehh, ehl, elp, thh))
  end
end
