-- Found by the option fuzzer (UBSan): plate.frequency = 1e308 was accepted (2 pi f overflows,
-- so the amplitude came out 0 and the plate velocity 0 * inf = NaN); the particles went NaN
-- and the next list build converted a NaN coordinate to int (cells.c). Now a frequency above
-- half the step rate, or an amplitude without a finite acceleration, is refused (tests/bad's
-- plate_frequency_huge.lua checks the message), and a NaN coordinate never reaches an int.
local sim, heavy, light, plate = bilayer.baseline{nx = 4, ny = 4, skin = 1e-308} -- a list build every step
pcall(function() plate.frequency = 1e308 end)
pcall(function() plate.amplitude = 1e305 end)
pcall(function() sim:run{steps = 1} end)
pcall(function() plate.gamma = 2 end)
pcall(function() sim:run{steps = 200} end)
