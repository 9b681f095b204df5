-- hertz.lua: one head-on Hertz-Mindlin binary collision, as bench/lammps/in.hertz sets it up;
-- prints the restitution and the law's own answer (bench/hertz_lammps.sh).
local E, nu, e = param("E", 1e8), param("nu", 0.3), param("e", 0.7)
local m1, m2, v, dt = param("m1", 92.5e-6), param("m2", 22.9e-6), param("v", 0.5), param("dt", 1e-6)
local sim = bilayer.new{box = {0.05, 0.05}, dt = dt, gravity = 0, seed = 1}
local a = sim:species{name = "a", mass = m1, radius = 1.5e-3}
local b = sim:species{name = "b", mass = m2, radius = 1.5e-3}
for _, x in ipairs{a, b} do
  for _, y in ipairs{a, b, "plate"} do
    sim:contact(x, y, {model = "hertz", E = E, nu = nu, e = e, mu = 0.5})
  end
end
sim:plate{}
local p = sim:particle(sim:add(a, {0.02, 0.025, 0.025}, {v / 2, 0, 0}))
local q = sim:particle(sim:add(b, {0.023 + 1e-6, 0.025, 0.025}, {-v / 2, 0, 0}))
sim:run{time = 2e-3}
print(string.format("RESTITUTION %.10f LAW %.10f", (q.vx - p.vx) / v, sim:law(a, b, v).e_n))
