-- The storage that follows space (sort_every, docs/benchmarks.md) is invisible to a script: the
-- same baseline run with its particles sorted by cell at every list rebuild and never sorted
-- ends in the same state by index to round-off (only the order of the force sums differs), and
-- every observer that follows particles by index (trajectory, snapshot, collisions, velocity
-- frames), the contacts and the glue see the same particles. A sorted run is deterministic,
-- on one thread and on two.
local C = require "bilayer.test"

local function run(sort, o)
  o = o or {}
  local sim, heavy, light = bilayer.baseline{nx = 20, ny = 20, c = 0.4, sort_every = sort,
                                             threads = o.threads or 1, thread_min = 0}
  for q = 3, 400, 3 do sim:particle(q).glued = true end -- a third of the heavy ones, by index
  -- (observers of contact events keep a run on one thread: none where threads are asked for)
  local obs = o.threads and {} or {
    traj = sim:observe("trajectory", {particles = {5, 450, 520}}),
    snap = sim:observe("snapshot", {species = light}),
    coll = sim:observe("collisions", {species = light}),
    vel = sim:observe("velocity", {species = light, frame = 2e-3, interval = 4e-3}),
  }
  sim:run{steps = o.steps or 3000, progress = false}
  local x, y, z, vx, vy, vz = sim:state()
  return {x, y, z, vx, vy, vz}, sim, obs
end

local function largest_difference(a, b, c0, c1)
  local worst = 0
  for c = c0, c1 do
    for i = 1, #a[c] do worst = math.max(worst, math.abs(a[c][i] - b[c][i])) end
  end
  return worst
end

local plain, sp, op = run(0)
local sorted, ss, os_ = run(1)
local again = run(1)
C.check(sp:stats().sorts == 0 and ss:stats().sorts == ss:stats().rebuilds and
        ss:stats().sorts > 10, "sort_every = 1: %d sorts in %d rebuilds; sort_every = 0: none",
        ss:stats().sorts, ss:stats().rebuilds)
C.check(ss.sort_every == 1 and bilayer.new{dt = 1e-5}.sort_every == 10, "sim.sort_every, default 10")
C.check(largest_difference(sorted, again, 1, 6) == 0, "sorted, run twice: bit-identical states")
local d, dv = largest_difference(plain, sorted, 1, 3), largest_difference(plain, sorted, 4, 6)
C.check(d < 1e-12 and dv < 1e-9, "sorted against never sorted, 3000 steps, by index: positions " ..
        "differ by %.2e m, velocities by %.2e m/s (round-off)", d, dv)
C.check(ss:particle(9).glued and not ss:particle(10).glued and
        math.abs(ss:particle(9).z - sp:particle(9).z) < 1e-12,
        "the particles glued by index are the same ones, riding the plate")

-- the observers, by index
local tp, ts = op.traj:result(), os_.traj:result()
local worst, same_rows = 0, #tp.time == #ts.time and #tp.time > 0
for k = 1, #tp.time do
  same_rows = same_rows and tp.particle[k] == ts.particle[k]
  worst = math.max(worst, math.abs(tp.x[k] - ts.x[k]), math.abs(tp.y[k] - ts.y[k]))
end
C.check(same_rows and worst < 1e-12, "trajectory of particles 5, 450, 520: %d rows, the same " ..
        "particles, positions within %.1e m", #tp.time, worst)
local np, ns = op.snap:result(), os_.snap:result()
local ordered = #np.index == #ns.index and #np.index > 100
for k = 1, #ns.index do
  ordered = ordered and ns.index[k] == np.index[k] and (k == 1 or ns.index[k] > ns.index[k - 1]) and
            math.abs(ns.x[k] - np.x[k]) < 1e-12
end
C.check(ordered, "snapshot of the light layer: %d rows in index order, the same positions", #ns.index)
local cp, cs = op.coll:result(), os_.coll:result()
-- (events of one step come in the order of the pair loop, which follows the storage: compared
-- as sets of rows)
local function rows(r)
  local t = {}
  for k = 1, #r.particle do
    t[#t + 1] = string.format("%.9f %d %d %.6e", r.t_end[k], r.particle[k], r.partner[k], r.vx_after[k])
  end
  table.sort(t)
  return t
end
local rp, rs = rows(cp), rows(cs)
local same_log = #rp == #rs and #rp > 20
for k = 1, #rs do same_log = same_log and rp[k] == rs[k] end
C.check(same_log and cp.count[1] == cs.count[1] and cp.count[2] == cs.count[2],
        "collisions of the light layer: %d events, the same particles, partners, times and " ..
        "velocities", #rs)
local vp, vs = op.vel:result(), os_.vel:result()
C.check(#vp.time == #vs.time and #vs.time >= 2 and math.abs(vp.F_h - vs.F_h) < 1e-9,
        "velocity frames across sorts: %d samples, F_h %.6f and %.6f", #vs.time, vp.F_h, vs.F_h)

-- the contacts now, by index
local function contact_set(sim)
  local set, n = {}, 0
  for _, c in ipairs(sim:contacts()) do -- (which of a pair is i follows the storage: unordered)
    local key = c.j and math.min(c.i, c.j) .. ":" .. math.max(c.i, c.j) or c.i .. ":plate"
    set[key] = c.fn
    n = n + 1
  end
  return set, n
end
local a, na = contact_set(sp)
local b, nb = contact_set(ss)
local same_contacts = na == nb and na > 30
for k, fn in pairs(a) do same_contacts = same_contacts and b[k] and math.abs(b[k] - fn) < 1e-9 end
C.check(same_contacts, "sim:contacts(): the same %d contacts by index, the same forces", nb)

-- the sums over the contacts with glued partners (the plate's force includes what the glued
-- particle exerts), and the coordination by species
-- (both runs go on, step for step, until the layer is on the plate)
local fp, fs = sp.plate_object.force, ss.plate_object.force
for _ = 1, 60 do
  if fp[3] > 0 then break end
  sp:run{steps = 100, progress = false}; ss:run{steps = 100, progress = false}
  fp, fs = sp.plate_object.force, ss.plate_object.force
end
local cop, cos = sp:coordination(), ss:coordination()
C.check(fp[3] > 0 and math.abs(fp[3] - fs[3]) < 1e-9 * fp[3] and math.abs(fp[1] - fs[1]) < 1e-12 and
        math.abs(cop.heavy - cos.heavy) < 1e-12 and math.abs(cop.light - cos.light) < 1e-12,
        "the plate's force (%.6g, %.6g N) and the coordination (heavy %.4f, light %.4f) with a " ..
        "third of the heavy layer glued, sorted and not", fp[3], fs[3], cos.heavy, cos.light)

-- two threads, sorted: deterministic, and one thread's physics to round-off
-- (a third of the heavy layer glued: the threads decide on rebuilds from a snapshot taken
-- before a sort recounts the glued runs)
local two, s2 = run(1, {threads = 2})
local two_again = run(1, {threads = 2})
local one_plain = run(0, {threads = 1})
C.check(s2.threads_used == 2 and s2:stats().sorts > 10, "two threads used (%d), %d sorts",
        s2.threads_used, s2:stats().sorts)
C.check(largest_difference(two, two_again, 1, 6) == 0, "two threads, sorted, run twice: bit-identical")
local d2 = largest_difference(two, one_plain, 1, 3)
C.check(d2 > 0 and d2 < 1e-12, "two threads sorted against one thread never sorted: " ..
        "positions within %.1e m (round-off)", d2)
C.check(not pcall(bilayer.new, {dt = 1e-5, sort_every = -1}), "sort_every < 0 is refused")
C.finish()
