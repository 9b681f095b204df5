-- Found by the option fuzzer (UBSan): a simulation without particles and a skin of 5e-324 has
-- an interaction range of 5e-324 m, so the cell count per side came out infinite, the shrink to
-- at most 4 cells a particle multiplied it by 0 and the NaN was converted to int (cells.c).
local sim = bilayer.new{dt = 1e-5, box = {0.006, 0.008}, skin = 5e-324}
sim:run{steps = 3}
