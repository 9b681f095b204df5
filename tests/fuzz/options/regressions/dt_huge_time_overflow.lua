-- Fuzz finding (a hang): dt = 1e308 was accepted, the second step's time overflowed to inf and
-- an observer's schedule then looped forever adding its interval to inf. The run now stops with
-- "the simulated time overflows at step 2", and the schedule jumps instead of looping.
sim = bilayer.new{dt = 1e308, box = {0.006, 0.008}}
sim:observe("power")
sim:run{steps = 1000000000}
