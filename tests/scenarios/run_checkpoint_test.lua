-- run_checkpoint_test.lua: the README's sim:run checkpoint promises: wall= writes checkpoints on
-- wall-clock time, checkpoint = false writes none (not even on an interrupt), left out an
-- interrupt saves next to the output (NAME.h5 -> NAME.ck.h5), and sim:run returns the steps of
-- the run and the steps it integrated.
local T = require "bilayer.test"
local function exists(path)
  local f = io.open(path)
  if f then f:close() end
  return f ~= nil
end
local function scene() return bilayer.baseline{nx = 4, ny = 4, coverage = 0.1} end

local sim = scene()
local total, ran = sim:run{steps = 300, checkpoint = {file = "wall.ck.h5", interval = 1e9, wall = 1e-9}}
T.check(exists("wall.ck.h5"), "checkpoint {wall = 1e-9}: wall.ck.h5 written on wall-clock time")
T.check(total == 300 and ran == 300, "sim:run returns the steps of the run and those integrated (%d, %d)", total, ran)

-- an interrupt (SIGTERM from a callback; system() ignores SIGINT while it waits)
local function interrupted(options)
  local s = scene()
  local sent = false
  options.steps, options.every = 2000, 100
  options.callback = function()
    if not sent then sent = true os.execute("kill -TERM $PPID") end
  end
  local ok, err = pcall(s.run, s, options)
  s:close()
  return ok, tostring(err)
end
local ok, err = interrupted{checkpoint = false}
T.check(not ok and err:find("interrupted") and not err:find("saved"),
        "checkpoint = false: interrupted, nothing saved (%s)", err)
T.check(not exists("run_checkpoint_test.ck.h5"), "checkpoint = false: no SCENARIO.ck.h5")
local out = scene()
out:output{file = "named.h5", overwrite = true}
local sent = false
ok, err = pcall(out.run, out, {steps = 2000, every = 100, callback = function()
  if not sent then sent = true os.execute("kill -TERM $PPID") end
end})
T.check(not ok and err:find("saved to named.ck.h5", 1, true) and exists("named.ck.h5"),
        "left out: the interrupt saves next to the output (%s)", tostring(err))
T.finish()
