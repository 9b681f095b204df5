-- SPDX-License-Identifier: GPL-3.0-or-later
-- A contact's tangential spring survives a change of which particle owns the pair: gluing the
-- lower-index partner of a sliding contact makes the other one the pair's owner at the next
-- list rebuild (cells.c), and the spring, stored as the owner's displacement, must change sign
-- with it. Before that was done the tangential force reversed in one step.
local T = require "bilayer.test"
local bilayer = require "bilayer"
local R, tn = 1.5e-3, 1e-3

-- The tangential force on particle b from its one contact now.
local function ft_on(sim, b)
  local c = sim:contacts()
  T.check(#c == 1, "one contact (%d listed)", #c)
  local f, s = c[1].ft, c[1].i == b and 1 or -1
  return {s * f[1], s * f[2], s * f[3]}
end

local sim = bilayer.new{box = {0.05, 0.05}, dt = tn / 100, gravity = 0, seed = 1}
sim:species{name = "a", mass = 1e-4, radius = R}
sim:species{name = "b", mass = 1e-4, radius = R}
for _, x in ipairs{"a", "b"} do
  for _, y in ipairs{"a", "b", "plate"} do sim:contact(x, y, {e = 0.7, tn = tn, mu = 10}) end
end
sim:plate{}
-- a running slowly into b while b slides past it along y: a sticking contact
local a = sim:add("a", {0.02, 0.025, 0.01}, {0.02, 0, 0})
local b = sim:add("b", {0.02 + 2 * R + 1e-7, 0.025, 0.01}, {0, 0.05, 0})
sim:run{time = tn / 10}
local before = ft_on(sim, b)
T.check(math.abs(before[2]) > 0, "the spring is loaded before the glue: F_t,y on b = %.3e N",
        before[2])
sim:glue(a)
sim:run{steps = 1}
local after = ft_on(sim, b)
local dot = before[1] * after[1] + before[2] * after[2] + before[3] * after[3]
local n0 = math.sqrt(before[1] ^ 2 + before[2] ^ 2 + before[3] ^ 2)
local d = math.sqrt((after[1] - before[1]) ^ 2 + (after[2] - before[2]) ^ 2 +
                    (after[3] - before[3]) ^ 2)
-- (one step adds about a tenth to the sticking spring; a reversed spring is a change of 200 %)
T.check(dot > 0 and d < 0.5 * n0, "the tangential force on b goes on across the glue: %.3e -> " ..
        "%.3e N (change %.1f %% of it)", before[2], after[2], 100 * d / n0)
T.finish()
