-- write_state.lua: settles the baseline in bilayer and writes it for LAMMPS: a data file
-- (atom_style sphere, with velocities and spins) and the coefficients of docs/model.md mapped to
-- pair_style granular and one fix wall/gran per species (PEERS.md).
--   bilayer scenario bench/lammps/write_state.lua [c=0.2] [settle=1] [dir=.] [mu=0.5] [glued=false]
local c = param("c", 0.2)
local settle = param("settle", 1)
local dir = param("dir", ".")
local mu = param("mu", 0.5)
local sim, heavy, light, plate = bilayer.baseline{c = c, mu = mu}
sim:run{time = settle, progress = false}
local lx, ly = sim.box[1], sim.box[2]
local species = {heavy, light}

local f = assert(io.open(dir .. "/state.data", "w"))
f:write(string.format("bilayer baseline c = %g after %g s\n\n%d atoms\n2 atom types\n\n", c, settle, sim.n))
f:write(string.format("0 %.17g xlo xhi\n0 %.17g ylo yhi\n-0.002 0.05 zlo zhi\n\nAtoms # sphere\n\n", lx, ly))
for i = 1, sim.n do
  local p = sim:particle(i)
  local s = p.species
  local t = s == heavy and 1 or 2
  local density = s.mass / (4 / 3 * math.pi * s.radius ^ 3)
  f:write(string.format("%d %d %.17g %.17g %.17g %.17g %.17g\n", i, t, 2 * s.radius, density, p.x, p.y, p.z))
end
f:write("\nVelocities\n\n")
for i = 1, sim.n do
  local p = sim:particle(i)
  f:write(string.format("%d %.17g %.17g %.17g %.17g %.17g %.17g\n", i, p.vx, p.vy, p.vz, p.wx, p.wy, p.wz))
end
f:close()

-- pair_style granular: hooke kn damp, damping velocity (absolute gamma_n), linear_history kt 0 mu
local g = assert(io.open(dir .. "/coeffs.lmp", "w"))
g:write("pair_style granular\n")
for a = 1, 2 do
  for b = a, 2 do
    local law = sim:law(species[a], species[b])
    g:write(string.format("pair_coeff %d %d hooke %.17g %.17g damping velocity tangential linear_history %.17g 0 %.17g\n",
                          a, b, law.kn, law.gamma, law.kt, law.mu))
  end
end
-- the plate: LAMMPS moves it as z = lo + A - A cos(w t); lo = -A starts it at its lowest point
local A, period = plate.amplitude, 1 / plate.frequency
g:write("group heavy type 1\ngroup light type 2\n")
for a = 1, 2 do
  local law = sim:law(species[a], "plate")
  g:write(string.format("fix wall%d %s wall/gran granular hooke %.17g %.17g damping velocity tangential linear_history %.17g 0 %.17g zplane %.17g NULL wiggle z %.17g %.17g\n",
                        a, a == 1 and "heavy" or "light", law.kn, law.gamma, law.kt, law.mu, -A, A, period))
end
g:close()
print(string.format("wrote %s/state.data (%d atoms) and %s/coeffs.lmp", dir, sim.n, dir))
