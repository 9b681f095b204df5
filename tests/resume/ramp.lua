-- tests/resume/ramp.lua: a Gamma ramp with observers (a camera-frame velocity, collisions, first
-- collisions, energy, power, contacts, contact_list) and HDF5 output, checkpointed every 0.05 s; die=T ends the process hard
-- (os.exit, as a crash would) at T. Prints the final state and results as exact hex floats.
local die = param("die", 0)
local tag = param("tag", "full")
local time = param("time", 0.3)
local sim, heavy, light, plate = bilayer.baseline{nx = 10, ny = 10, c = 0.3, seed = 3}
sim:output{file = tag .. ".h5", interval = 0.02, overwrite = true}
local v = sim:observe("velocity", {species = light, start = 0.05})
local c = sim:observe("collisions", {species = light})
local fc = sim:observe("first_collision", {species = light, partner = heavy})
local e = sim:observe("energy", {})
local cam = sim:observe("velocity", {species = heavy, frame = 0.003, interval = 0.0101})
local pw = sim:observe("power", {})
local ct = sim:observe("contacts", {})
local cl = sim:observe("contact_list", {interval = 0.02})
sim:run{time = 0.1}
plate:ramp{gamma = 3, time = 0.2}
sim:run{time = time, checkpoint = {file = tag .. ".ck.h5", interval = 0.05}, interval = 0.001,
        callback = function(s) if die > 0 and s.time >= die - 1e-9 then os.exit(3) end end}
local x, y, z, vx, vy, vz = sim:state()
local h = 0
for i = 1, #x do h = h + x[i] * 1.1 + y[i] * 1.3 + z[i] * 1.7 + vx[i] + vy[i] * 0.9 + vz[i] * 0.7 end
local r, rc, rf, re, rcam = v:result(), c:result(), fc:result(), e:result(), cam:result()
local rp, rct, rcl = pw:result(), ct:result(), cl:result()
local lsum = 0
for k = 1, #rcl.time do lsum = lsum + rcl.i[k] * rcl.fn[k] + rcl.j[k] * rcl.ft_x[k] end
print(string.format("state %a F %a T %a coll %a %a fc %d energy %d %a cam %a power %d %a %a " ..
      "contacts %d %a list %d %a step %d", h, r.F_h, r.temperature_mean, rc.count[1], rc.count[2],
      #rf.same_h + #rf.other_h, #re.time, re.total[#re.total], rcam.F_h, #rp.time,
      rp.injected_mean, rp.dissipated_mean, #rct.time, rct.coordination_heavy[#rct.time], #rcl.time, lsum, sim.step))
