-- A run's result does not depend on how it is cut into runs: the end of a step does the next
-- step's first half in the same pass where nothing looks at the state between them (no
-- observer, hook, guard step or end of a run), and that must give the bits of separate passes.
-- The same steps as one run (fused steps), as runs of one step (none fused), as runs of 64
-- and 7 steps (cut across the guards' steps), and with an observer attached (none fused), at
-- one and two threads, glued and not.
local C = require "bilayer.test"

local function state(o, cut)
  local sim, heavy = bilayer.baseline{nx = 16, ny = 16, c = 0.4, threads = o.threads,
                                      thread_min = 0}
  if o.glued then heavy:glue() end
  if o.observe then sim:observe("velocity", {species = heavy, interval = 1e-3}) end
  local steps = 1500
  local done = 0
  while done < steps do
    local n = math.min(cut, steps - done)
    sim:run{steps = n, progress = false, checkpoint = false}
    done = done + n
  end
  local s = {sim:state()}
  for i = 1, sim.n do
    local w = sim:particle(i).spin
    s[7] = s[7] or {}; s[8] = s[8] or {}; s[9] = s[9] or {}
    s[7][i], s[8][i], s[9][i] = w[1], w[2], w[3]
  end
  return s, sim
end

local function same(a, b)
  for c = 1, 9 do
    for i = 1, #a[c] do
      if a[c][i] ~= b[c][i] then return false, c, i end
    end
  end
  return true
end

for _, threads in ipairs{1, 2} do
  for _, glued in ipairs{false, true} do
    local o = {threads = threads, glued = glued}
    local whole = state(o, 1500)
    local what = string.format("%d thread(s)%s", threads, glued and ", heavy glued" or "")
    for _, cut in ipairs{1, 7, 64} do
      local ok, c, i = same(whole, state(o, cut))
      C.check(ok, "%s: one run of 1500 steps and runs of %d steps give the same bits%s", what,
              cut, ok and "" or string.format(" (field %d of particle %d differs)", c, i))
    end
    local ok = same(whole, state({threads = threads, glued = glued, observe = true}, 1500))
    C.check(ok, "%s: the same bits with an observer attached", what)
  end
end
C.finish()
