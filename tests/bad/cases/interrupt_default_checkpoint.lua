-- SIGINT without checkpoint=: the state still goes to SCENARIO.ck.h5, and the message says so
local sim = bilayer.baseline{nx = 16, ny = 16}
sim:run{time = 1000}
