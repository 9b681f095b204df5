-- tests/resume/interrupt.lua: a Gamma ramp 2 -> 3 over most of the run, with observers (velocity,
-- camera-frame velocity, collisions, first collisions, energy) and HDF5 output, for the
-- interrupt-and-resume test (interrupt.sh). sigat=T makes the callback send SIGTERM to its own
-- process at T (the stop then happens inside Lua code); 0 leaves it to the test's kill, which
-- waits for TAG.t, the simulated time written every 0.05 s.
-- Prints the final state and results as exact hex floats.
local tag = param("tag", "full")
local sigat = param("sigat", 0)
local sim, heavy, light, plate = bilayer.baseline{nx = 16, ny = 16, c = 0.3, seed = 5}
sim:output{file = tag .. ".h5", interval = 0.05, overwrite = true}
local v = sim:observe("velocity", {species = light, start = 0.05})
local c = sim:observe("collisions", {species = light})
local fc = sim:observe("first_collision", {species = light, partner = heavy})
local e = sim:observe("energy", {interval = 0.01})
local cam = sim:observe("velocity", {species = heavy, frame = 0.003, interval = 0.0101})
sim:run{time = 0.1}
plate:ramp{gamma = 3, time = 2}
local sent = false
sim:run{time = 2.4, checkpoint = {file = tag .. ".ck.h5", interval = 0.5}, interval = 0.001,
        callback = function(s)
          if s.step % 5000 == 0 then
            local f = io.open(tag .. ".t", "w")
            f:write(string.format("%.4f\n", s.time))
            f:close()
          end
          if sigat > 0 and not sent and s.time >= sigat - 1e-9 then
            sent = true
            os.execute("kill -TERM $PPID") -- system() ignores SIGINT while it waits
          end
        end}
local x, y, z, vx, vy, vz = sim:state()
local h = 0
for i = 1, #x do h = h + x[i] * 1.1 + y[i] * 1.3 + z[i] * 1.7 + vx[i] + vy[i] * 0.9 + vz[i] * 0.7 end
local r, rc, rf, re, rcam = v:result(), c:result(), fc:result(), e:result(), cam:result()
print(string.format("state %a F %a T %a coll %a %a fc %d energy %d %a cam %a step %d", h, r.F_h,
      r.temperature_mean, rc.count[1], rc.count[2], #rf.same_h + #rf.other_h, #re.time,
      re.total[#re.total], rcam.F_h, sim.step))
