-- SPDX-License-Identifier: GPL-3.0-or-later
-- watched.lua: a small baseline run with a live view, for tests/view/*.sh: prints the view's
-- URL and the particle count, then runs until the file named by stop= exists (or for 120 s).
local stop = param("stop", "stop")
local fps = param("fps", 10)
local sim, heavy, light = bilayer.baseline{nx = 12, ny = 12, coverage = 0.3}
heavy:glue() -- the page colours glued particles apart: both kinds are drawn
local url = sim:view{port = 0, fps = fps}
print(string.format("VIEW %s particles %d heavy %d light %d", url, heavy:count() + light:count(),
                    heavy:count(), light:count()))
io.stdout:flush()
local t0 = bilayer.clock()
while bilayer.clock() - t0 < 120 do
  sim:run{time = 0.01, progress = false, checkpoint = false}
  local f = io.open(stop)
  if f then f:close() break end
end
print(string.format("DONE t = %.3f s", sim.time))
