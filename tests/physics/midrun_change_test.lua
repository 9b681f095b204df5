-- A callback that changes the scene in the middle of a run (a function observer or a run's
-- callback that glues or unglues particles, adds one, changes a contact law or attaches an
-- observer of contact events) changes it as
-- if the run had stopped there and a new one started: the run goes on from the changed scene
-- prepared anew. Each change is made once from inside a run and once between two runs that
-- stop and start at the same step, and the two must give the same bits, at one and two
-- threads (where the change makes the run take another number of threads, from then on); a
-- particle glued mid-run must not move relative to the plate from then on, and the
-- run must leave a state that checkpoints. (Before, the runs of mobile and glued particles, the
-- laws' kernel and the threads' sums stayed as the run had started: a particle glued by an
-- observer went on being integrated, drifting off its place on the plate, for the rest of the
-- run.)
local C = require "bilayer.test"

local STEP0, AT, AFTER = 300, 5, 40 -- warm-up steps, change after AT more, then AFTER more

local function scene(threads, name)
  local n = bilayer.baseline{nx = 8, ny = 8, c = 0.5, seed = 5}.n
  -- two threads: every thread always, but where the heavy layer is glued, as many mobile
  -- particles a thread as the whole scene has for two: the glued layer drops the run to one
  local sim, heavy, light = bilayer.baseline{nx = 8, ny = 8, c = 0.5, threads = threads,
                                             thread_min = name:match "_layer$" and n // 2 or 0,
                                             seed = 5}
  sim:run{steps = STEP0, progress = false, checkpoint = false}
  return sim, heavy, light
end

-- The changes: each takes the scene and returns what the checks need.
local changes = {
  glue = function(sim) sim:glue(1) end,
  unglue = function(sim) sim:unglue(2) end, -- particle 2 glued before the run (below)
  glue_layer = function(sim, heavy) heavy:glue() end, -- 2 threads: thread_min drops the run to 1
  unglue_layer = function(sim, heavy) -- glued before the run; 2 threads: the run takes 2 from 1
    for i = 1, sim.n do if sim:particle(i).glued then sim:unglue(i) end end
  end,
  add = function(sim)
    sim:add("light", {0.5 * sim.box[1], 0.5 * sim.box[2], 0.02}, {0.1, 0, -0.2})
  end,
  events = function(sim) -- 2 threads: contact events are recorded on one
    sim:observe("collisions", {species = "light"})
  end,
  hertz = function(sim)
    sim:contact("heavy", "heavy", {model = "hertz", E = 1e7, nu = 0.3, e = 0.9, mu = 0.5})
  end,
}

local function bits(sim)
  local s = {sim:state()}
  for i = 1, sim.n do
    local w = sim:particle(i).spin
    for c = 1, 3 do s[6 + c] = s[6 + c] or {}; s[6 + c][i] = w[c] end
  end
  return s
end

local function differs(a, b)
  if #a[1] ~= #b[1] then return string.format("%d particles against %d", #a[1], #b[1]) end
  for c = 1, 9 do
    for i = 1, #a[c] do
      if a[c][i] ~= b[c][i] then return string.format("field %d of particle %d differs", c, i) end
    end
  end
end

-- how: "observer" (a function observer every step), "callback" (sim:run's callback=), "split"
-- (two runs, the change between them, a function observer that does nothing attached too)
local function run(name, threads, how)
  local sim, heavy = scene(threads, name)
  if name == "unglue" then sim:glue(2) end
  if name == "unglue_layer" then heavy:glue() end
  local team, threaded = sim.threads_used, sim:stats().threaded_steps
  local change, stuck = changes[name], {}
  local start = sim.step
  local function watch(s)
    if s.step == start + AT then
      change(s, heavy)
      if name == "glue" then
        local p = s:particle(1)
        stuck = {x = p.x, y = p.y, dz = p.z - s.plate_object.height}
      end
    elseif stuck.x then
      local p = s:particle(1)
      local dz = p.z - s.plate_object.height
      if p.x ~= stuck.x or p.y ~= stuck.y or math.abs(dz - stuck.dz) > 1e-14 then
        stuck.moved = stuck.moved or string.format("step %d: moved by (%.3g, %.3g, %.3g) m",
                                                   s.step, p.x - stuck.x, p.y - stuck.y,
                                                   dz - stuck.dz)
      end
    end
  end
  local o = {progress = false, checkpoint = false}
  if how == "observer" then
    sim:observe(watch, {every = 1})
    o.steps = AT + AFTER
    sim:run(o)
  elseif how == "callback" then
    o.steps, o.every, o.callback = AT + AFTER, 1, watch
    sim:run(o)
  else
    sim:observe(function() end, {every = 1})
    o.steps = AT
    sim:run(o)
    change(sim, heavy)
    o.steps = AFTER
    sim:run(o)
  end
  C.check(sim.step == start + AT + AFTER, "%s, %s, %d thread(s): %d steps run (%d asked)", name,
          how, threads, sim.step - start, AT + AFTER)
  if (name:match "_layer$" or name == "events") and threads == 2 then
    local want = name == "unglue_layer" and {1, 2} or {2, 1}
    C.check(team == want[1] and sim.threads_used == want[2],
            "%s, %s: %d thread(s) before, %d after (%d, %d)", name, how, want[1], want[2], team,
            sim.threads_used)
    -- (one and two threads give the same bits on this small scene: the team is counted)
    local steps = sim:stats().threaded_steps - threaded
    C.check(steps == (want[1] == 2 and AT or AFTER),
            "%s, %s: %d steps run by two threads (%d expected: the team follows the change)",
            name, how, steps, want[1] == 2 and AT or AFTER)
  end
  return sim, stuck
end

for _, threads in ipairs{1, 2} do
  for _, name in ipairs{"glue", "unglue", "glue_layer", "unglue_layer", "events", "add", "hertz"} do
    local split = bits(run(name, threads, "split"))
    for _, how in ipairs{"observer", "callback"} do
      local sim, stuck = run(name, threads, how)
      local what = string.format("%s from %s at %d thread(s)", name,
                                 how == "observer" and "an observer" or "a callback", threads)
      local d = differs(bits(sim), split)
      C.check(not d, "%s: the bits of the run stopped, changed and run on%s", what,
              d and " (" .. d .. ")" or "")
      if name == "glue" then
        C.check(stuck.x and not stuck.moved, "%s: the particle glued mid-run stays on the plate%s",
                what, stuck.moved and " (" .. stuck.moved .. ")" or "")
      end
      local path = os.tmpname()
      local ok, err = pcall(sim.checkpoint, sim, path)
      os.remove(path)
      C.check(ok, "%s: the state after the run checkpoints%s", what, ok and "" or " (" .. tostring(err) .. ")")
    end
  end
end
C.finish()
