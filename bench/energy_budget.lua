-- SPDX-License-Identifier: GPL-3.0-or-later
-- energy_budget.lua: how well the energy budget closes in a steady state of the baseline: the
-- mean power the plate injects against the mean power dissipated in the contacts (dashpots and
-- friction) plus the change of the mechanical energy over the window (the power observer
-- sampled every step, rectangle sums).
--   bilayer scenario bench/energy_budget.lua [c=0.2] [transient=2] [window=2] [every=1] [nx=50]
--     [glued=false]
local c = param("c", 0.2)
local transient = param("transient", 2)
local window = param("window", 2)
local every = param("every", 1)
local nx = param("nx", 50)
local glued = param("glued", false)
local sim, heavy = bilayer.baseline{c = c, nx = nx, ny = nx}
if glued then heavy:glue() end
sim:run{time = transient, progress = false, checkpoint = false}
local e0, t0 = sim:energy().total, sim.time
local pw = sim:observe("power", {every = every, start = sim.time})
local clock = bilayer.clock()
sim:run{time = window, progress = false, checkpoint = false}
local wall = bilayer.clock() - clock
local e1, t1 = sim:energy().total, sim.time
local r = pw:result()

-- means over the samples after the window's first (each stands for the step that led to it)
local function mean(x) local s = 0 for k = 2, #x do s = s + x[k] end return s / (#x - 1) end
-- block error of the mean residual injected - dissipated (16 blocks: samples correlate in time)
local function block_err(x, y)
  local n, nb = #x - 1, 16
  local len, means = n // nb, {}
  for b = 0, nb - 1 do
    local s = 0
    for k = b * len + 2, (b + 1) * len + 1 do s = s + x[k] - y[k] end
    means[#means + 1] = s / len
  end
  local m, v = 0, 0
  for _, x_ in ipairs(means) do m = m + x_ / nb end
  for _, x_ in ipairs(means) do v = v + (x_ - m) ^ 2 / (nb - 1) end
  return math.sqrt(v / nb)
end
local inj, dis = mean(r.injected), mean(r.dissipated)
local dEdt = (e1 - e0) / (t1 - t0)
local mismatch = inj - dis - dEdt
local by_type = {}
for k, v in pairs(r) do
  if type(v) == "table" and k:match("^dashpot_") then
    by_type[#by_type + 1] = string.format("%s %.4g", k, mean(v))
  end
  if type(v) == "table" and k:match("^friction_") then
    by_type[#by_type + 1] = string.format("%s %.4g", k, mean(v))
  end
end
table.sort(by_type)
print(string.format("BUDGET c=%.2f%s window %.2f s (%d samples, every %d steps, %.0f s wall): " ..
                    "injected %.6g W, dissipated %.6g W (dashpot %.6g, friction %.6g), dE/dt %.4g W, " ..
                    "mismatch %.4g W = %.3g %% of injected (statistical error of injected - " ..
                    "dissipated %.2g W)", c, glued and " glued" or "", t1 - t0, #r.time, every,
                    wall, inj, dis, mean(r.dashpot), mean(r.friction), dEdt, mismatch,
                    100 * mismatch / inj, block_err(r.injected, r.dissipated)))
print("BY_TYPE " .. table.concat(by_type, ", "))
