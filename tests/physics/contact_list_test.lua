-- SPDX-License-Identifier: GPL-3.0-or-later
-- The contact_list observer: at each sample it records exactly the contacts sim:contacts()
-- lists at that moment (pairs and plate contacts, overlap, normal and tangential force), one row
-- each, and its rows reach the output file. A row of three spheres on a fixed plate, the outer
-- two closing on the middle one.
local T = require "bilayer.test"
local bilayer = require "bilayer"
local P = bilayer.paper
local tn = 1e-3
local sim = bilayer.new{box = {0.05, 0.05}, dt = tn / 100, gravity = 9.81, seed = 1}
sim:species{name = "heavy", mass = P.heavy_mass, radius = P.radius}
sim:contact("heavy", "heavy", {e = 0.7, tn = tn, mu = 0.5})
sim:contact("heavy", "plate", {e = 0.7, tn = tn, mu = 0.5})
sim:plate{}
local R = P.radius
for k = 0, 2 do sim:add("heavy", {0.02 + 2 * R * k, 0.025, R * 0.9999}, {0.02 * (1 - k), 0.01, 0}) end
sim:output{file = "contact_list.h5", interval = 1}
local obs = sim:observe("contact_list", {every = 10})
sim:run{steps = 30}
local now = sim:contacts()
local r = obs:result()
local t_last = r.time[#r.time]
T.near(t_last, sim.time, 1e-15, "the last sample is at the end of the run")
local rows = {}
for k = 1, #r.time do if r.time[k] == t_last then rows[#rows + 1] = k end end
T.check(#now == 5 and #rows == #now, "%d rows at the last sample, %d contacts listed (2 pairs, " ..
        "3 with the plate)", #rows, #now)
local worst = 0
for n, c in ipairs(now) do
  local k = rows[n]
  T.check(r.i[k] == c.i and r.j[k] == (c.plate and 0 or c.j),
          "row %d: contact %d-%s", n, r.i[k], r.j[k] == 0 and "plate" or string.format("%d", r.j[k]))
  local d = {r.overlap[k] - c.overlap, r.fn[k] - c.fn, r.nx[k] - c.normal[1],
             r.ny[k] - c.normal[2], r.nz[k] - c.normal[3], r.ft_x[k] - c.ft[1],
             r.ft_y[k] - c.ft[2], r.ft_z[k] - c.ft[3]}
  for _, x in ipairs(d) do worst = math.max(worst, math.abs(x)) end
end
T.check(worst == 0, "the rows equal sim:contacts() at that moment (largest difference %g)", worst)
T.check(r.fn[rows[1]] > 0 and math.abs(r.ft_y[rows[1]]) > 0,
        "a pair contact carries a normal (%.3g N) and a tangential force (%.3g N)",
        r.fn[rows[1]], r.ft_y[rows[1]])
local times, distinct = {}, 0
for k = 1, #r.time do
  if not times[r.time[k]] then times[r.time[k]], distinct = true, distinct + 1 end
end
T.check(distinct == 4, "every sample listed: steps 0, 10, 20 and 30 (%d sample times, %d rows)",
        distinct, #r.time)
sim:close()
local f = io.popen("h5ls -r contact_list.h5 2>&1")
local listing = f:read("a")
f:close()
T.check(listing:find("/observables/contact_list/ft_x", 1, true) ~= nil,
        "the rows are in the output file (/observables/contact_list/)")
T.finish()
